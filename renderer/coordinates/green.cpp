#include "renderer/coordinates/green.h"
