#include "renderer/render/parallel.h"
