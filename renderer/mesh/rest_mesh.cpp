#include "renderer/mesh/rest_mesh.h"
