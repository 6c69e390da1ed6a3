#include "renderer/image/image_io.h"
