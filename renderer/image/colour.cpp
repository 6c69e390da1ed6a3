#include "renderer/image/colour.h"
