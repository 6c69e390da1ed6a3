#include "renderer/raster/rasterizer.h"
