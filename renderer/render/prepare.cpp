#include "renderer/render/prepare.h"
