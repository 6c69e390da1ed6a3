#include "scene/scene_io.h"
