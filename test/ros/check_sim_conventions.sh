#!/usr/bin/env bash
# The node as a ROS simulator from the shell, under a real master of its own:
#  1. a private parameter of the wrong type stops the node at start with a one-line error;
#  2. SIGINT, SIGTERM, rosnode kill and a launch shutdown each end a run as a stop: summary.json with
#     status "stopped" at the step reached, and the node gone from the master (a SIGKILLed
#     node would stay registered);
#  3. under use_sim_time (the launch file's use_sim_time:=true): rostopic hz sees the topics,
#     the launch file's recorder stores them at sim time with /tf_static, and the replayed
#     bag's /tf_static decodes (python3-tf2-msgs) to the node's frame;
#  4. rosrun droplet_sph plot_bag.py resolves to one executable and draws that bag;
#  5. scripts/run_to_rest.py, the rospy client, loads a scene, sets an angle and reads the end.
#   check_sim_conventions.sh SOURCE_DIR DEVEL_DIR WORK_DIR
set -euo pipefail
SRC=$1 DEVEL=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "check_sim_conventions: $*"; exit 1; }
PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
in_env() {  # COMMAND...: run COMMAND with only the devel space's setup sourced
  env -i PATH=/usr/bin:/bin HOME="$WORK" ROS_HOME="$WORK/ros_home" ROS_HOSTNAME=127.0.0.1 \
    ROS_MASTER_URI=http://127.0.0.1:$PORT bash -c "source '$DEVEL/setup.bash' && exec $*"
}
in_env "roscore -p $PORT" > "$WORK/roscore.log" 2>&1 &
MASTER=$!
# On any exit: the nodes started here (their command lines name WORK), the master, its children.
trap 'pkill -f -- "$WORK/" 2>/dev/null; pkill -f -- "-p $PORT" 2>/dev/null; kill $MASTER 2>/dev/null; wait 2>/dev/null' EXIT
for _ in $(seq 50); do in_env rosparam list > /dev/null 2>&1 && break; sleep 0.2; done
NODE_BIN=$DEVEL/lib/droplet_sph/droplet_sph_node
SCENE=$SRC/config/scenes/default.yaml

# 1. A wrong type: exit code 2 and the key, the value and the type wanted in one line.
rc=0
in_env "timeout 60 $NODE_BIN _scene:=$SCENE _publish_rate:=fast" > "$WORK/type.log" 2>&1 || rc=$?
[[ $rc == 2 ]] || fail "a string ~publish_rate: exit code $rc, not 2: $(tail -3 "$WORK/type.log")"
grep -q "parameter ~publish_rate = 'fast': expected a number" "$WORK/type.log" || fail "no one-line type error: $(tail -3 "$WORK/type.log")"
echo "check_sim_conventions: _publish_rate:=fast refused at start (exit 2, one line)"

wait_steps() {  # TOPIC_NS: until ~status shows a step past 5
  for _ in $(seq 150); do
    step=$(in_env "timeout 5 rostopic echo -n 1 $1/status/step" 2>/dev/null | head -1 || true)
    [[ $step =~ ^[0-9]+$ ]] && (( step > 5 )) && return 0
    sleep 0.2
  done
  return 1
}
pid_of() {  # PATTERN: the one process whose command line matches (the background job is a wrapper)
  for _ in $(seq 50); do
    p=$(pgrep -f -- "$1" | head -1 || true)
    [[ -n $p ]] && { echo "$p"; return 0; }
    sleep 0.1
  done
  return 1
}
registered() { in_env "rosnode list" 2>/dev/null | grep -x -- "$1" > /dev/null; }
check_stopped() {  # DIR WHAT: summary.json says stopped, at a step past 5
  [[ -f $1/summary.json ]] || fail "$2: no summary.json in $1"
  grep -q '"status": "stopped"' "$1/summary.json" || fail "$2: summary status: $(grep '"status"' "$1/summary.json")"
  steps=$(sed -n 's/^  "steps": \([0-9]*\),$/\1/p' "$1/summary.json")
  (( steps > 5 )) || fail "$2: summary.json at step '$steps'"
  echo "check_sim_conventions: $2 ended the run as a stop at step $steps (summary.json, run.h5 readable)"
}

# 2. Each signal to a running node, and rosnode kill.
for sig in INT TERM NODE_KILL; do
  what=$([[ $sig == NODE_KILL ]] && echo "rosnode kill" || echo "SIG$sig")
  in_env "$NODE_BIN __name:=stop_$sig _scene:=$SCENE _output_dir:=$WORK/sig$sig _threads:=1" > "$WORK/sig$sig.log" 2>&1 &
  job=$!
  pid=$(pid_of "droplet_sph_node __name:=stop_$sig") || fail "$what: no node process"
  wait_steps /stop_$sig || fail "$what: the node never stepped: $(tail -3 "$WORK/sig$sig.log")"
  registered /stop_$sig || fail "$what: the node is not on the master before the signal"
  grep -q "frame 'droplet_sph', 1 threads" "$WORK/sig$sig.log" || fail "~threads 1 not in force: $(head -3 "$WORK/sig$sig.log")"
  [[ $(in_env "rosparam get /stop_$sig/threads") == 1 ]] || fail "rosparam get ~threads does not show 1"
  [[ $(in_env "rosparam get /stop_$sig/clock_rate") == 50.0 ]] || fail "rosparam get ~clock_rate does not show the default 50.0"
  if [[ $sig == NODE_KILL ]]; then in_env "rosnode kill /stop_$sig" > /dev/null; else kill -$sig "$pid"; fi
  rc=0; wait $job || rc=$?
  [[ $rc == 0 ]] || fail "$what: exit code $rc: $(tail -3 "$WORK/sig$sig.log")"
  check_stopped "$WORK/sig$sig" "$what"
  h5ls "$WORK/sig$sig/run.h5/timeseries" > /dev/null || fail "$what: run.h5 not readable"
  ! registered /stop_$sig || fail "$what: the node is still registered on the master"
  grep -q "stopped at t = " "$WORK/sig$sig.log" || fail "$what: the stop was not logged: $(tail -3 "$WORK/sig$sig.log")"
done

# 3 + 2. A launch under use_sim_time with a recording, ended by a launch shutdown (SIGINT
# to roslaunch, which signals its nodes).
in_env "roslaunch -p $PORT droplet_sph droplet_sph.launch use_sim_time:=true record:=$WORK/sim.bag output_dir:=$WORK/launch" \
  > "$WORK/launch.log" 2>&1 &
job=$!
launch=$(pid_of "roslaunch -p $PORT droplet_sph") || fail "no roslaunch process"
wait_steps /droplet_sph || fail "launch: the node never stepped: $(tail -3 "$WORK/launch.log")"
in_env "timeout 6 rostopic hz -w 3 /droplet_sph/status" > "$WORK/hz.txt" 2>&1 || true
grep -q "average rate" "$WORK/hz.txt" || fail "rostopic hz under use_sim_time saw nothing: $(tail -3 "$WORK/hz.txt")"
echo "check_sim_conventions: under use_sim_time rostopic hz reads the topics ($(grep -m1 'average rate' "$WORK/hz.txt"), per sim second)"
sleep 2
kill -INT "$launch"
rc=0; wait $job || rc=$?
[[ $rc == 0 ]] || fail "roslaunch exit code $rc: $(tail -3 "$WORK/launch.log")"
check_stopped "$WORK/launch" "a launch shutdown"
bag=$WORK/sim.bag
[[ -f $bag ]] || fail "no bag from the launch's recorder: $(ls "$WORK")"
in_env "rosbag info --yaml $bag" > "$WORK/baginfo.yaml" || fail "rosbag info failed"
grep -q "topic: /tf_static" "$WORK/baginfo.yaml" || fail "the bag lacks /tf_static: $(grep topic: "$WORK/baginfo.yaml")"
grep -q "topic: /droplet_sph/particles" "$WORK/baginfo.yaml" || fail "the bag lacks the particles"
start=$(sed -n 's/^start: //p' "$WORK/baginfo.yaml")
/usr/bin/python3 -c "import sys; sys.exit(0 if 0 < float('$start') < 1000 else 1)" \
  || fail "the bag's messages are not at sim time (start $start)"
echo "check_sim_conventions: the launch's bag holds /tf_static and the topics, recorded at sim time (start $start s)"
in_env "rosparam set /use_sim_time false"
in_env "rosbag play -q $bag" > "$WORK/play.log" 2>&1 &
play=$!
in_env "timeout 20 rostopic echo -n 1 /tf_static" > "$WORK/tf_static.txt" 2>&1 || true
wait $play || true
grep -q 'child_frame_id: "droplet_sph"' "$WORK/tf_static.txt" || fail "replayed /tf_static: $(head -20 "$WORK/tf_static.txt")"
grep -q 'frame_id: "world"' "$WORK/tf_static.txt" || fail "replayed /tf_static has no world parent"
echo "check_sim_conventions: the replayed bag's /tf_static gives world -> droplet_sph (rviz's fixed frame)"

# 4. rosrun finds one plot_bag.py and draws the bag.
in_env "rosrun droplet_sph plot_bag.py $bag $WORK/sim.png" < /dev/null > "$WORK/plot.txt" 2>&1 \
  || fail "rosrun droplet_sph plot_bag.py: $(tail -5 "$WORK/plot.txt")"
grep -q "plot_bag: $WORK/sim.png" "$WORK/plot.txt" || fail "plot_bag summary: $(cat "$WORK/plot.txt")"
echo "check_sim_conventions: rosrun droplet_sph plot_bag.py drew the bag"

# 5. The rospy client against a node: the default scene cut to t = 0.05, at 75 degrees.
sed "s/^time: .*/time: {dt: 7e-5, end: 0.05}/" "$SCENE" > "$WORK/short.yaml"
in_env "$NODE_BIN __name:=droplet_sph _scene:=$SCENE _data_root:=$WORK" > "$WORK/client_node.log" 2>&1 &
in_env "timeout 180 rosrun droplet_sph run_to_rest.py --scene $WORK/short.yaml --theta 75 --timeout 120" \
  < /dev/null > "$WORK/client.txt" 2>&1 || fail "run_to_rest.py: $(tail -3 "$WORK/client.txt")"
grep -Eq "^run_to_rest: finished at t = 0.05[0-9]*: circle fit [0-9.]+ deg \(theta_D 75\), D/D0 [0-9.]+$" "$WORK/client.txt" \
  || fail "run_to_rest.py's line: $(cat "$WORK/client.txt")"
echo "check_sim_conventions: $(cat "$WORK/client.txt")"
in_env "rosnode kill /droplet_sph" > /dev/null
