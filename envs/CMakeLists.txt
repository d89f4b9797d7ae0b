# hipbot::envs — worlds and robots: state, dynamics, obstacles and their motion, signed distances;
# the Panda's model (envs/data/panda.yaml, with its sources and licences) and kinematics.
hipbot_module(envs SOURCES planar_world.cc panda_model.cc panda_kinematics.cc panda_world.cc
              dual_arm.cc mema_world.cc
              PRIVATE_DEPS yaml-cpp)
# default_panda_model() reads the source tree's data file; an installed copy is in
# share/hipbot/panda.yaml (load_panda_model takes any path).
set_source_files_properties(panda_model.cc PROPERTIES COMPILE_DEFINITIONS
                            HIPBOT_PANDA_YAML="${CMAKE_CURRENT_SOURCE_DIR}/data/panda.yaml")
install(FILES data/panda.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/hipbot)
