#include "scene/timeline.h"
