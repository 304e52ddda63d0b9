"""An HCDR (cables and active joint motors) through ROS 2 over DDS (issue 26): the FASTKIT star
(Table I row 5, its two mobile bases driven) with `trispace run --robot ros2` against `trispace
virtual-robot --transport ros2`, each test on a DDS domain of its own (ros_common's ros2 environment).

The active joints come on joint_states, the lengths on cable_states; DDS keeps no order between
the two topics. The runner must estimate from the joints of the lengths' own tick (JointPairing,
docs/ros2.md), not from the newest that arrived: here the robot writes each tick's joint_states
0.3 ms after its cable_states, so the newest joints at a cable sample's arrival are always the
previous tick's, and only holding the sample for its own pairs them."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "ros"))
from ros_common import SOURCE, TRANSPORT, read_log, ros_env, run_online, start_virtual_robot, stop  # noqa: E402,F401

assert TRANSPORT == "ros2", "run through ctest (ros2.hcdr), which sets TRISPACE_TRANSPORT=ros2"

FASTKIT = os.path.join(SOURCE, "experiments", "fastkit_star.yaml")
DURATION = 2.0  # s: 400 periods at 200 Hz
DELAY = 3e-4    # s: joint_states after cable_states, within the robot's 1 ms tick


def test_hcdr_estimates_from_the_joints_of_the_lengths_tick(ros_env, tmp_path):
    robot, stats = start_virtual_robot(ros_env, "--joint-states-delay", str(DELAY), experiment=FASTKIT)
    out_dir = tmp_path / "fastkit"
    try:
        run = run_online(ros_env, str(out_dir), "--duration", str(DURATION), experiment=FASTKIT)
        out, err = run.communicate(timeout=120)
    finally:
        stop(robot)
    assert run.returncode == 0, out + err
    summary = json.load(open(out_dir / "summary.json"))
    fb = summary["feedback"]
    print("\nFASTKIT over ROS 2, joint_states 0.3 ms after cable_states: feedback", json.dumps(fb))
    print("loop:", json.dumps(summary["loop"]), "rmse:", summary["rmse"])
    print("virtual robot:", open(stats).read().replace("\n", " "))
    assert summary["success"] and summary["robot"] == "ros2", summary
    steps = summary["steps"]
    assert steps == round(DURATION * 200), steps
    assert fb["rejected"] == 0, fb
    rows = read_log(out_dir / "log.csv")
    assert len(rows) == steps
    # Estimated from joints of another tick than the lengths': the newest-arrival pairing gave
    # that in every period here (see docs/ros2.md for the numbers). A VM freeze makes the robot
    # run its missed ticks back to back, and a batch read after it finds the newest joints ahead of
    # its first cable samples: those few are counted too, hence the margin.
    assert fb["joints_unpaired"] <= 0.05 * steps, fb
    assert json.load(open(stats))["commands"] >= 0.95 * steps
