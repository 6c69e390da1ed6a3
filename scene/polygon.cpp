#include "scene/polygon.h"
