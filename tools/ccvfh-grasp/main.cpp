// ccvfh-grasp: segments.json + predictions.csv + robot.json -> plan.json (joint angles per
// waypoint); --check re-verifies a plan; --print-robot writes a ready robot.json.
#include <CLI/CLI.hpp>

#include "grasp_commands.hpp"
#include "tool_runner.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Plans collision-free pick-and-place grasps (grasp point = whole object's centre) for a UR arm.\n"
               "Example: ccvfh-grasp --segments seg/segments.json --predictions out/predictions.csv "
               "--robot robot.json --output plan.json\n"
               "         ccvfh-grasp --check plan.json --robot robot.json   (exit 3 when a waypoint fails)\n"
               "         ccvfh-grasp --print-robot ur5 --output robot.json",
               "ccvfh-grasp"};
  ccvfh::tools::addCommonOptions(app);
  ccvfh::tools::GraspCli cli;
  app.add_option("--segments", cli.segments, "segments.json of ccvfh-segment (repeat for several scenes)");
  app.add_option("--predictions", cli.predictions, "predictions.csv of ccvfh-eval classify");
  app.add_option("--robot", cli.robot, "robot.json: arm, limits, tool, camera_to_base, offsets, place poses");
  app.add_option("--output", cli.output, "plan.json (or robot.json with --print-robot); '-' for stdout");
  app.add_option("--check", cli.check, "verify PLAN.json against --robot by forward kinematics and limits");
  app.add_option("--print-robot", cli.print_robot, "write the default robot.json for MODEL (ur3 ur5 ur10 ur3e ur5e "
                                                   "ur10e ur16e) and exit");
  app.add_option("--cloud", cli.clouds, "scene cloud of each --segments (default: its input.path)");
  app.add_option("--grasp-point", cli.plan.grasp_point, "object-centre (default) or visible-centroid (the paper's)");
  app.add_option("--approach", cli.plan.approach, "search (default: checked candidates) or paper (one top-down grasp)");
  app.add_option("--top-down-yaws", cli.plan.candidates.top_down_yaws, "top-down candidates over 180 degrees (6)");
  app.add_option("--side-approaches", cli.plan.candidates.side_approaches, "side candidates, 30 degrees apart (7)");
  app.add_option("--collision-margin", cli.plan.candidates.collision_margin, "m around the swept gripper (0.005)");
  app.add_option("--jobs", cli.plan.jobs,
                 "threads fitting the objects' shapes and checking their grasps (0: all cores; the plan is the same "
                 "for any value)");
  app.add_option("--round-ratio", cli.plan.round_ratio,
                 "minor/major horizontal spread above which an object is round (default 0.8)");
  app.add_flag("!--any-elbow", cli.plan.prefer_elbow_up, "do not prefer elbow-up solutions");
  app.add_option("--check-tolerance", cli.check_options.position_tolerance,
                 "--check position tolerance in m (default 1e-6)");
  auto* check = app.get_option("--check");
  auto* print = app.get_option("--print-robot");
  check->excludes(print)->excludes("--segments")->excludes("--predictions")->excludes("--cloud");
  print->excludes("--segments")->excludes("--predictions")->excludes("--robot");
  return ccvfh::tools::runTool(app, argc, argv, [&] {
    ccvfh::tools::setUpForOneFrame();  // its threads help with one scene at a time
    if (!cli.print_robot.empty()) return ccvfh::tools::runPrintRobot(cli);
    if (!cli.check.empty()) return ccvfh::tools::runCheck(cli);
    return ccvfh::tools::runPlan(cli);
  });
}
