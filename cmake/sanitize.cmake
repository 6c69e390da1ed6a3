# MORPHOX_SANITIZE: a comma list of sanitizers (e.g. address,undefined) that every target is
# compiled and linked with. tools/setup.sh builds the test suite this way into build-asan/ for
# CI; the libraries morphox links (OpenImageIO, TBB, yaml-cpp) stay uninstrumented, which
# AddressSanitizer and UndefinedBehaviorSanitizer both allow.
set(MORPHOX_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")

if(MORPHOX_SANITIZE)
  if(MORPHOX_FUZZ)
    message(FATAL_ERROR "MORPHOX_FUZZ already instruments with ASan and UBSan; "
                        "leave MORPHOX_SANITIZE empty")
  endif()
  # Every report is fatal (a non-zero exit), so a test that triggers one fails.
  add_compile_options(-fsanitize=${MORPHOX_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MORPHOX_SANITIZE})
endif()
