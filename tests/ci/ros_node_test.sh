#!/usr/bin/env bash
# ctest `ci/ros_node` (issue 21, the node with real ROS parts): `vireloc run
# scenarios/default.yaml --record-bag` gives a map and a bag of the run; a real roscore,
# vireloc_node on the map, `rosbag play --clock` of the bag, `rostopic echo` of
# /initialpose. Every relocalization attempt on the bag (/vireloc/lost) must get an
# /initialpose; each is checked against the bag's ground truth in the map frame
# (/ground_truth/pose_in_map at the same stamp): all within the LiDAR localizer's window
# (5 m, 30 deg), the median within 0.5 m and 5 deg. As a control the same check against
# the ground truth of the next attempt must fail, so a check that accepts anything fails
# this test too.
#
#   tests/ci/ros_node_test.sh VIRELOC_CLI BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail

[ "$#" -eq 4 ] || { echo "usage: $0 VIRELOC_CLI BUILD_DIR SOURCE_DIR WORK_DIR" >&2; exit 2; }
cli="$1"
build_dir="$2"
source_dir="$3"
work="$4"
python=/usr/bin/python3  # Debian's, where python3-rosbag lives
fail() { echo "ros_node: FAIL: $*" >&2; exit 1; }
step() { echo "ros_node: [${SECONDS} s] $*"; }
rm -rf "$work"
mkdir -p "$work"

# A private master: another port per run, so parallel tests do not meet.
export ROS_MASTER_URI="http://127.0.0.1:$((20000 + $$ % 20000))"
export ROS_HOME="$work/ros_home" ROS_LOG_DIR="$work/ros_log" ROS_IP=127.0.0.1
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  wait 2> /dev/null || true
  rm -f "$work"/*.bag
}
trap cleanup EXIT

step "run with --record-bag"
status=0
"$cli" run "$source_dir/scenarios/default.yaml" --out "$work/run" --record-bag "$work/run.bag" \
  > "$work/run.log" 2>&1 || status=$?
[ "$status" -le 1 ] || { cat "$work/run.log" >&2; fail "run --record-bag exited $status"; }

step "install the node"
cmake --install "$build_dir" --prefix "$work/prefix" --component ros > "$work/install.log"
node="$work/prefix/lib/vireloc/vireloc_node"
[ -x "$node" ] || fail "the install has no lib/vireloc/vireloc_node"

step "roscore on $ROS_MASTER_URI"
roscore -p "${ROS_MASTER_URI##*:}" > "$work/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 60); do rosparam list > /dev/null 2>&1 && break; sleep 0.5; done
rosparam list > /dev/null 2>&1 || { cat "$work/roscore.log" >&2; fail "roscore did not come up"; }

step "vireloc_node refuses bad parameters with exit 2"
expect_bad() {  # PATTERN ARGS...
  local pattern="$1"; shift
  local status=0
  rosparam delete /vireloc_node > /dev/null 2>&1 || true  # _name:= values stay on the master
  timeout 60 "$node" "$@" > "$work/bad.log" 2>&1 || status=$?
  [ "$status" -eq 2 ] || { cat "$work/bad.log" >&2; fail "vireloc_node $* exited $status, not 2"; }
  grep -q -- "$pattern" "$work/bad.log" || { cat "$work/bad.log" >&2; fail "vireloc_node $*: no '$pattern'"; }
}
expect_bad "~map: the visual map file must be given" _camera_topics:=/forward/image_raw
expect_bad "~top_k = 0: must be in \[1, 100\]" _map:=x.vmap _camera_topics:=/a/image_raw _top_k:=0
expect_bad "~detections_topics: 1 topics for 2 cameras" _map:=x.vmap _camera_topics:=/a/image_raw,/b/image_raw \
  _detections_topics:=/a/detections
expect_bad "$work/missing.vmap" _map:="$work/missing.vmap" _camera_topics:=/a/image_raw

step "roslaunch vireloc vireloc.launch"
rosparam delete /vireloc_node > /dev/null 2>&1 || true
ROS_PACKAGE_PATH="$work/prefix/share" CMAKE_PREFIX_PATH="$work/prefix" \
  roslaunch vireloc vireloc.launch map:="$work/run/visual_map.vmap" \
  camera_topics:=/forward/image_raw,/upward/image_raw \
  detections_topics:=/forward/detections,/upward/detections upright_objects:=true \
  use_sim_time:=true > "$work/node.log" 2>&1 &
pids+=($!)
# Not `rosservice list | grep -q`: with pipefail, grep leaving early fails the pipe.
node_up() { local services; services=$(rosservice list 2> /dev/null) || true; grep -q /vireloc_node/relocalize <<< "$services"; }
for _ in $(seq 1 60); do node_up && break; sleep 0.5; done
node_up || { cat "$work/node.log" >&2; fail "vireloc_node did not come up"; }
rostopic echo -p /initialpose > "$work/initialpose.csv" 2> "$work/echo.log" &
pids+=($!)
sleep 2  # the subscriber connects before the first message

step "rosbag play --clock"
rosbag play --clock --quiet -r 4 "$work/run.bag" > "$work/play.log" 2>&1 || { cat "$work/play.log" >&2; fail "rosbag play failed"; }
sleep 3  # the last attempt's answer
kill "${pids[2]}" 2> /dev/null || true

check() {  # BAG INITIALPOSE_CSV SHIFT
  "$python" - "$@" <<'PY'
import csv, math, statistics, sys
import rosbag
bag, echoed, shift = sys.argv[1], sys.argv[2], int(sys.argv[3])
lost, truth = [], {}
with rosbag.Bag(bag) as b:
    for topic, msg, t in b.read_messages(topics=["/vireloc/lost", "/ground_truth/pose_in_map"]):
        if topic == "/vireloc/lost":
            lost.append(t.to_nsec())
        else:
            truth[msg.header.stamp.to_nsec()] = msg.pose
def yaw(qx, qy, qz, qw):
    return math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
answers = {}
with open(echoed) as f:
    for row in csv.DictReader(f):
        answers[int(row["field.header.stamp"])] = row
if not lost:
    sys.exit("no /vireloc/lost in the bag")
errors = []
for i, stamp in enumerate(lost):
    if stamp not in answers:
        sys.exit(f"attempt {i} at {stamp * 1e-9:.3f} s: no /initialpose")
    a, g = answers[stamp], truth[lost[(i + shift) % len(lost)]]
    p = "field.pose.pose."
    d = math.hypot(float(a[p + "position.x"]) - g.position.x, float(a[p + "position.y"]) - g.position.y)
    ya = yaw(*(float(a[p + "orientation." + k]) for k in "xyzw"))
    yg = yaw(g.orientation.x, g.orientation.y, g.orientation.z, g.orientation.w)
    dyaw = math.degrees(abs((ya - yg + math.pi) % (2 * math.pi) - math.pi))
    errors.append((d, dyaw))
    print(f"attempt {i}: {d:.3f} m, {dyaw:.2f} deg")
worst = max(e[0] for e in errors), max(e[1] for e in errors)
median = statistics.median(e[0] for e in errors), statistics.median(e[1] for e in errors)
within_half = sum(1 for d, a in errors if d <= 0.5 and a <= 5)
print(f"{len(errors)} attempts: median {median[0]:.3f} m {median[1]:.2f} deg, worst {worst[0]:.3f} m "
      f"{worst[1]:.2f} deg, within 0.5 m and 5 deg {within_half}/{len(errors)}")
if worst[0] > 5 or worst[1] > 30:
    sys.exit("a guess outside the localizer's window (5 m, 30 deg)")
if median[0] > 0.5 or median[1] > 5:
    sys.exit("median beyond 0.5 m / 5 deg")
PY
}
step "/initialpose against the ground truth"
check "$work/run.bag" "$work/initialpose.csv" 0 || { tail -20 "$work/node.log" >&2; fail "the node's /initialpose is not where the robot was"; }
step "control: the next attempt's ground truth must not pass"
check "$work/run.bag" "$work/initialpose.csv" 1 > /dev/null 2>&1 && fail "the check accepted another attempt's pose"
step "passed"
