# hipbot::envs — worlds and robots: state, dynamics, obstacles and their motion, signed distances.
hipbot_module(envs SOURCES planar_world.cc)
