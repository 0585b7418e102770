# gpgstack_names: one name table per enum, used both ways (value → name, name →
# value). Header only, no dependencies: every library may use it.
add_library(gpgstack_names INTERFACE)
add_library(gpgstack::names ALIAS gpgstack_names)
gpgstack_install_library(gpgstack_names)
target_include_directories(gpgstack_names INTERFACE include)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
