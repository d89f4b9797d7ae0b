# hipbot::envs_panda — the Panda box-to-box world: the robot's model (data/panda.yaml, with its
# sources and licences) and kinematics, the world, its experts, rollout cost and episode.
hipbot_module(envs_panda
  SOURCES model.cc kinematics.cc world.cc experts.cc rollout.cc episode.cc unit.cc
  PUBLIC_DEPS hipbot::blending hipbot::experts
  PRIVATE_DEPS yaml-cpp)
# default_panda_model() reads the source tree's data file; an installed copy is in
# share/hipbot/panda.yaml (load_panda_model takes any path).
set_source_files_properties(model.cc PROPERTIES COMPILE_DEFINITIONS
                            HIPBOT_PANDA_YAML="${CMAKE_CURRENT_SOURCE_DIR}/data/panda.yaml")
install(FILES data/panda.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/hipbot)
