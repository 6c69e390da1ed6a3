#include "renderer/coordinates/mean_value.h"
