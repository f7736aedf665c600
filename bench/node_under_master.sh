# Sourced by the bench scripts that watch a bare node (node_memory.sh, million.sh), from the
# repository root after a build: the ROS environment (scripts/ros_env.sh), a master of the
# script's own on $PORT and droplet_sph_node on SCENE ($1), logs in $OUT; $NODE is its pid, and
# both stop when the script exits.
source scripts/ros_env.sh
roscore -p "$PORT" > "$OUT/roscore.log" 2>&1 &
MASTER=$!
trap 'kill $NODE $MASTER 2>/dev/null; wait 2>/dev/null' EXIT
sleep 3
devel/lib/droplet_sph/droplet_sph_node _scene:="$1" > "$OUT/node.log" 2>&1 &
NODE=$!
