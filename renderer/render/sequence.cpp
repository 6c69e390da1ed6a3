#include "renderer/render/sequence.h"
