# Install rules and the CMake package (find_package(gpgstack)).
#
#   gpgstack_install_library(<target>)
#     Installs a library and adds it to the export set as gpgstack::<short>, <short>
#     being <target> without its gpgstack_ prefix (gpgstack_solver -> gpgstack::solver,
#     matching the in-tree alias). Its public headers, the include/ folder next to the
#     calling CMakeLists.txt, go to <prefix>/include when that folder exists. One call
#     after add_library is all a new library needs; where in the file does not matter.
#     Static, shared and header-only (INTERFACE) libraries all work.
#
#   gpgstack_install_program(<target>...)
#     Installs executables to <prefix>/bin.
#
#   gpgstack_install_package()
#     Called once, at the end of the top-level CMakeLists.txt: makes the installed
#     libraries' usage requirements relocatable (see below), installs the export set,
#     gpgstackConfig.cmake, gpgstackConfigVersion.cmake and config/.
#
# A library's CMakeLists keeps writing the usual in-tree form,
#   target_include_directories(gpgstack_x PUBLIC include)
#   target_link_libraries(gpgstack_x PUBLIC ... PRIVATE ... gpgstack_warnings)
# and gpgstack_install_package() rewrites, on the installed targets only:
#   - every include directory inside the source or build tree to
#     $<BUILD_INTERFACE:...>, and adds $<INSTALL_INTERFACE:include> when headers are
#     installed (generated headers of the IDL libraries stay build-tree only);
#   - gpgstack_warnings, which a static library's PRIVATE link puts into its link
#     interface as $<LINK_ONLY:gpgstack_warnings>, to $<BUILD_INTERFACE:...>, so the
#     project's warning flags never reach the export.
# Nothing changes in the build tree: the rewritten values evaluate to the same there.
#
# A new third-party dependency of an installed library (even a PRIVATE one: a static
# library's PRIVATE dependencies are linked by its users) also needs a find_dependency
# line in cmake/gpgstackConfig.cmake.in.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GPGSTACK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/gpgstack CACHE STRING
  "Where gpgstackConfig.cmake goes, relative to the install prefix")
set(GPGSTACK_INSTALL_CONFIGDIR ${CMAKE_INSTALL_DATADIR}/gpgstack/config CACHE STRING
  "Where the repository's config/ (scenarios, DDS and QoS profiles) goes")
mark_as_advanced(GPGSTACK_INSTALL_CMAKEDIR GPGSTACK_INSTALL_CONFIGDIR)

# Targets that exist only to build gpgstack and must never be exported.
set(GPGSTACK_BUILD_ONLY_TARGETS gpgstack_warnings)

function(gpgstack_install_library target)
  if(ARGN)
    message(FATAL_ERROR "gpgstack_install_library(${target}): unexpected arguments ${ARGN}")
  endif()
  if(NOT TARGET ${target})
    message(FATAL_ERROR "gpgstack_install_library: no target ${target}")
  endif()
  string(REGEX REPLACE "^gpgstack_" "" short ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${short})
  install(TARGETS ${target} EXPORT gpgstackTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(headers OFF)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    set(headers ON)
  endif()
  set_target_properties(${target} PROPERTIES GPGSTACK_INSTALLS_HEADERS ${headers})
  set_property(GLOBAL APPEND PROPERTY GPGSTACK_INSTALLED_LIBRARIES ${target})
endfunction()

function(gpgstack_install_program)
  install(TARGETS ${ARGN} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# $<BUILD_INTERFACE:dir> for a plain directory inside the source or build tree.
function(_gpgstack_build_tree_only_dirs out)
  set(result)
  foreach(dir IN LISTS ARGN)
    if(NOT dir MATCHES "^\\$<" AND IS_ABSOLUTE "${dir}")
      cmake_path(IS_PREFIX PROJECT_SOURCE_DIR "${dir}" NORMALIZE in_source)
      cmake_path(IS_PREFIX PROJECT_BINARY_DIR "${dir}" NORMALIZE in_build)
      if(in_source OR in_build)
        set(dir "$<BUILD_INTERFACE:${dir}>")
      endif()
    endif()
    list(APPEND result "${dir}")
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

function(_gpgstack_make_relocatable target)
  foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs ${target} ${property})
    if(dirs)
      _gpgstack_build_tree_only_dirs(dirs ${dirs})
      set_target_properties(${target} PROPERTIES ${property} "${dirs}")
    endif()
  endforeach()
  get_target_property(headers ${target} GPGSTACK_INSTALLS_HEADERS)
  if(headers)
    target_include_directories(${target} INTERFACE
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  endif()

  get_target_property(libs ${target} INTERFACE_LINK_LIBRARIES)
  if(libs)
    set(result)
    foreach(lib IN LISTS libs)
      foreach(build_only IN LISTS GPGSTACK_BUILD_ONLY_TARGETS)
        if(lib STREQUAL build_only)
          set(lib "$<BUILD_INTERFACE:${build_only}>")
        elseif(lib STREQUAL "$<LINK_ONLY:${build_only}>")
          set(lib "$<BUILD_INTERFACE:$<LINK_ONLY:${build_only}>>")
        endif()
      endforeach()
      list(APPEND result "${lib}")
    endforeach()
    set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${result}")
  endif()
endfunction()

function(gpgstack_install_package)
  get_property(targets GLOBAL PROPERTY GPGSTACK_INSTALLED_LIBRARIES)
  set(exported)
  foreach(target IN LISTS targets)
    _gpgstack_make_relocatable(${target})
    get_target_property(short ${target} EXPORT_NAME)
    list(APPEND exported ${short})
  endforeach()

  install(EXPORT gpgstackTargets NAMESPACE gpgstack:: FILE gpgstackTargets.cmake
    DESTINATION ${GPGSTACK_INSTALL_CMAKEDIR})

  # Used by gpgstackConfig.cmake.in.
  set(GPGSTACK_EXPORTED_LIBRARIES ${exported})
  set(GPGSTACK_CONFIG_DIR_RELATIVE ${GPGSTACK_INSTALL_CONFIGDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gpgstackConfig.cmake.in
    ${PROJECT_BINARY_DIR}/gpgstackConfig.cmake
    INSTALL_DESTINATION ${GPGSTACK_INSTALL_CMAKEDIR}
    PATH_VARS GPGSTACK_CONFIG_DIR_RELATIVE)
  # 0.x: a minor release may break the API (semantic versioning), so find_package(
  # gpgstack 0.1) accepts 0.1.* only; from 1.0 on, any release of the same major.
  if(PROJECT_VERSION_MAJOR EQUAL 0)
    set(compatibility SameMinorVersion)
  else()
    set(compatibility SameMajorVersion)
  endif()
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/gpgstackConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY ${compatibility})
  install(FILES ${PROJECT_BINARY_DIR}/gpgstackConfig.cmake
                ${PROJECT_BINARY_DIR}/gpgstackConfigVersion.cmake
    DESTINATION ${GPGSTACK_INSTALL_CMAKEDIR})

  install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${GPGSTACK_INSTALL_CONFIGDIR})
endfunction()
