#pragma once
// Fixture for the layer_order_detects_upward_include test: the mesh layer may not include render.
#include "renderer/render/prepare.h"
