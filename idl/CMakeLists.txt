# The DDS types, generated at build time from the same IDL files for both vendors:
#   gpgstack_idl_cyclone  C types and descriptors by idlc (Cyclone DDS)
#   gpgstack_idl_fastdds  C++ types and PubSubTypes by fastddsgen 2.3 (Fast DDS 2.9)
# Without type objects (-typeobject): Cyclone 0.10 rejects Fast DDS 2.9's
# TYPE_INFORMATION and the two would never match (see config/dds/README.md).
set(GPGSTACK_IDL_FILES world_state plan parameter_estimates vehicle_parameters telemetry)

find_program(FASTDDSGEN fastddsgen REQUIRED)  # a wrapper around a jar: needs java at build time
find_package(Java COMPONENTS Runtime REQUIRED)
if(TARGET CycloneDDS::idlc)
  set(IDLC $<TARGET_FILE:CycloneDDS::idlc>)
else()
  find_program(IDLC idlc REQUIRED)
endif()

# Both generators name their headers after the IDL file, so each gets its own
# folder under one include root: #include "cyclone_idl/plan.h", "fastdds_idl/plan.h".
set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(cyclone_dir ${gen_root}/cyclone_idl)
set(fast_dir ${gen_root}/fastdds_idl)
file(MAKE_DIRECTORY ${cyclone_dir} ${fast_dir})
set(cyclone_sources)
set(fast_sources)
foreach(name ${GPGSTACK_IDL_FILES})
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  add_custom_command(
    OUTPUT ${cyclone_dir}/${name}.c ${cyclone_dir}/${name}.h
    COMMAND ${IDLC} -o ${cyclone_dir} ${idl}
    DEPENDS ${idl}
    COMMENT "idlc ${name}.idl"
    VERBATIM)
  list(APPEND cyclone_sources ${cyclone_dir}/${name}.c)
  set(fast_out ${fast_dir}/${name}.h ${fast_dir}/${name}.cxx ${fast_dir}/${name}PubSubTypes.h
               ${fast_dir}/${name}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${fast_out}
    COMMAND ${FASTDDSGEN} -replace -d ${fast_dir} ${idl} > ${fast_dir}/${name}.log
    DEPENDS ${idl}
    COMMENT "fastddsgen ${name}.idl")
  list(APPEND fast_sources ${fast_out})
endforeach()

# Generated code is compiled without the project's warning flags.
add_library(gpgstack_idl_cyclone STATIC ${cyclone_sources})
target_include_directories(gpgstack_idl_cyclone SYSTEM PUBLIC ${gen_root} PRIVATE ${cyclone_dir})
target_link_libraries(gpgstack_idl_cyclone PUBLIC CycloneDDS::ddsc)
set_target_properties(gpgstack_idl_cyclone PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(gpgstack_idl_fastdds STATIC ${fast_sources})
target_include_directories(gpgstack_idl_fastdds SYSTEM PUBLIC ${gen_root} PRIVATE ${fast_dir})
target_link_libraries(gpgstack_idl_fastdds PUBLIC fastrtps fastcdr)
set_target_properties(gpgstack_idl_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Installed because the static gpgstack_transport links them (PRIVATE, hence
# $<LINK_ONLY:...> in its link interface); their headers stay in the build tree.
gpgstack_install_library(gpgstack_idl_cyclone)
gpgstack_install_library(gpgstack_idl_fastdds)
