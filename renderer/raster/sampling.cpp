#include "renderer/raster/sampling.h"
