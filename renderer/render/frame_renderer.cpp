#include "renderer/render/frame_renderer.h"
