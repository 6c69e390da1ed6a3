#pragma once
/// MORPHOX_API marks what the shared library libmorphox exports: the functions and classes
/// declared in include/morphox/. Everything else in the library is hidden.

#define MORPHOX_API __attribute__((visibility("default")))
