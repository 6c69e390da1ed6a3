#include "scene/frame_spec.h"
