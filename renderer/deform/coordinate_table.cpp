#include "renderer/deform/coordinate_table.h"
