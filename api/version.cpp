// The shared library's own unit (the rest of libmorphox is morphox_api, linked whole).
#include "morphox/morphox.h"

namespace morphox {

const char* version() {
  return MORPHOX_VERSION;
}

}  // namespace morphox
