# hipbot::blending — the generic layer, naming no world: the planning problem, blenders (RMPflow,
# HiPBOT, HiPBI, NLopt black box), the agents' combination, the controller loop.
hipbot_module(blending
  SOURCES
    agent_blend.cc
    parameters.cc
    blender.cc
    builtin_blenders.cc
    fixed_blender.cc
    ot_blender.cc
    cem_blender.cc
    control_loop.cc
    data_files.cc
  PUBLIC_DEPS hipbot::experts hipbot::solvers nlohmann_json::nlohmann_json
  PRIVATE_DEPS ${CMAKE_DL_LIBS}
)
# hipbot's version and commit, rewritten at every build when they changed: `hipbot --version`,
# the results' meta.json and the plugins' ABI key (plugin.h) name what the binary was built from.
# Installed with the headers, since plugins compile it into their key.
set(HIPBOT_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/hipbot_version.h)
add_custom_target(hipbot_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${HIPBOT_VERSION_HEADER} -P ${PROJECT_SOURCE_DIR}/cmake/HipbotVersion.cmake
  BYPRODUCTS ${HIPBOT_VERSION_HEADER}
  COMMENT "hipbot version and commit")
add_dependencies(hipbot_blending hipbot_version_header)
target_include_directories(hipbot_blending PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
install(FILES ${HIPBOT_VERSION_HEADER} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hipbot)
# The data folder relative to the libraries' folder: the same in the build tree and the install.
set_source_files_properties(data_files.cc PROPERTIES COMPILE_DEFINITIONS
                            HIPBOT_LIB_TO_DATA="${HIPBOT_LIB_TO_DATA}")
if(HIPBOT_HAVE_NLOPT)
  target_sources(hipbot_blending PRIVATE blackbox_blender.cc)
  target_link_libraries(hipbot_blending PRIVATE NLopt::nlopt)
  target_compile_definitions(hipbot_blending PRIVATE HIPBOT_HAVE_NLOPT)
endif()
