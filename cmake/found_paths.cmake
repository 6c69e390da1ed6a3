# The paths the configure found on this machine, for the CTest entry `package_closure`
# (tests/tools/package_closure.sh), which checks that each belongs to a Debian package that
# tools/setup.sh installs. Included once, from the top CMakeLists.txt; at the end of the top
# directory it writes ${PROJECT_BINARY_DIR}/found_paths.txt, one `ORIGIN=PATH[;PATH…]` a line:
#   - for every target the project builds: its include directories as compiled, which hold
#     those of every imported target it uses, also of those found in subdirectories
#     (PNG::PNG, found in renderer/image/), whose properties the top directory cannot read;
#   - for every imported target of the top directory that a project target links, directly
#     or through other imported targets: IMPORTED_LOCATION*, IMPORTED_IMPLIB*, its include
#     and link directories and the absolute paths of its INTERFACE_LINK_LIBRARIES. Targets
#     a package declares but the build does not use (OpenImageIO::oiiotool) are left out.
# The check reads the cache entries (PNG_LIBRARY_RELEASE, OpenImageIO_DIR, …) from
# CMakeCache.txt itself.

# The absolute paths in VALUE (a list that may hold generator expressions, which are not
# evaluated: `$<$<CONFIG:Debug>:/usr/lib/libx_d.so>` gives /usr/lib/libx_d.so).
function(_morphox_absolute_paths value out)
  set(paths "")
  foreach(item IN LISTS value)
    string(REGEX MATCHALL "(^|[:>])/[^;<>]*" found "${item}")
    foreach(path IN LISTS found)
      string(REGEX REPLACE "^[:>]" "" path "${path}")
      list(APPEND paths "${path}")
    endforeach()
  endforeach()
  set(${out} "${paths}" PARENT_SCOPE)
endfunction()

function(_morphox_directories_below dir out)
  set(dirs "${dir}")
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    _morphox_directories_below("${subdir}" below)
    list(APPEND dirs ${below})
  endforeach()
  set(${out} "${dirs}" PARENT_SCOPE)
endfunction()

# The names in a list of link items, generator expressions taken apart
# (`$<LINK_ONLY:ZLIB::ZLIB>` gives ZLIB::ZLIB).
function(_morphox_link_names value out)
  string(REGEX REPLACE "\\$<[A-Za-z_]+:" ";" value "${value}")
  string(REPLACE ">" ";" value "${value}")
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

function(_morphox_imported_paths target out)
  set(properties INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES
                 INTERFACE_LINK_DIRECTORIES INTERFACE_LINK_LIBRARIES)
  get_target_property(type ${target} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    list(APPEND properties IMPORTED_LOCATION IMPORTED_IMPLIB)
    get_target_property(configs ${target} IMPORTED_CONFIGURATIONS)
    foreach(config IN LISTS configs)
      string(TOUPPER "${config}" config)
      list(APPEND properties IMPORTED_LOCATION_${config} IMPORTED_IMPLIB_${config})
    endforeach()
  endif()
  set(lines "")
  foreach(property IN LISTS properties)
    get_target_property(value ${target} ${property})
    if(value)
      _morphox_absolute_paths("${value}" paths)
      if(paths)
        string(APPEND lines "${target} ${property}=${paths}\n")
      endif()
    endif()
  endforeach()
  set(${out} "${lines}" PARENT_SCOPE)
endfunction()

function(morphox_write_found_paths output)
  set(content "")
  set(queue "")
  _morphox_directories_below("${PROJECT_SOURCE_DIR}" dirs)
  foreach(dir IN LISTS dirs)
    get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
        # A generator expression, evaluated by file(GENERATE) below.
        string(APPEND content
               "${target} INCLUDE_DIRECTORIES=$<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>\n")
      endif()
      foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
        get_target_property(value ${target} ${property})
        if(value)
          _morphox_absolute_paths("${value}" paths)
          if(paths)
            string(APPEND content "${target} ${property}=${paths}\n")
          endif()
          _morphox_link_names("${value}" names)
          list(APPEND queue ${names})
        endif()
      endforeach()
    endforeach()
  endforeach()

  # The imported targets the project uses (those of subdirectories are not visible here).
  set(seen "")
  while(queue)
    list(POP_FRONT queue name)
    if(NOT TARGET "${name}" OR name IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${name}")
    get_target_property(aliased "${name}" ALIASED_TARGET)
    if(aliased)
      list(APPEND queue "${aliased}")
      continue()
    endif()
    get_target_property(imported "${name}" IMPORTED)
    if(NOT imported)
      continue()
    endif()
    _morphox_imported_paths("${name}" lines)
    string(APPEND content "${lines}")
    get_target_property(value "${name}" INTERFACE_LINK_LIBRARIES)
    if(value)
      _morphox_link_names("${value}" names)
      list(APPEND queue ${names})
    endif()
  endwhile()
  file(GENERATE OUTPUT "${output}" CONTENT "${content}")
endfunction()

# At the end of the top directory, when every find_package of the configure has run.
cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}"
               CALL morphox_write_found_paths "${PROJECT_BINARY_DIR}/found_paths.txt")
