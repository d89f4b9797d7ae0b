// `hipbot run`'s episode entry point refuses what it cannot run, naming the field or the cause.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "experiments/episode_run.h"

namespace hipbot::experiments {
namespace {

std::string message_of(const RunSpec& spec) {
  try {
    run_spec_episode(spec);
  } catch (const std::exception& error) {
    return error.what();
  }
  return "accepted";
}

TEST(EpisodeRun, AnUnknownWorldListsTheKnownOnes) {
  RunSpec spec;
  spec.env = "mars";
  EXPECT_EQ(message_of(spec), "env: unknown world 'mars' (known: box, maze, panda, mema)");
}

TEST(EpisodeRun, APandaSceneThatCannotBePlacedSaysWhy) {
  RunSpec spec;
  spec.env = "panda";
  spec.method = "rmpflow";
  spec.panda.obstacle_radius = 2.0;  // touches the arm wherever it goes
  EXPECT_THROW(run_spec_episode(spec), std::runtime_error);
  EXPECT_NE(message_of(spec).find("no place for obstacle 0 of seed 7"), std::string::npos) << message_of(spec);
}

TEST(EpisodeRun, AnUnwritableTrajectoryNamesTheField) {
  for (const char* env : {"panda", "mema"}) {
    SCOPED_TRACE(env);
    RunSpec spec;
    spec.env = env;
    spec.method = "rmpflow";
    spec.panda.max_steps = spec.mema.max_steps = 3;
    spec.trajectory_csv = "/nonexistent-folder/trajectory.csv";
    EXPECT_EQ(message_of(spec), "trajectory: cannot write '/nonexistent-folder/trajectory.csv'");
  }
}

}  // namespace
}  // namespace hipbot::experiments
