# hipbot::envs — the worlds, one folder each: its world (state, dynamics, obstacles, signed
# distances), its experts, its rollout cost, its episode. Each folder is its own library.
add_subdirectory(planar)
add_subdirectory(panda)
add_subdirectory(mema)
