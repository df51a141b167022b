#!/usr/bin/env bash
# ctest ros.agent_node: grld runs the pendulum with agent/communicator over communicator/ros;
# grl_ros_agent runs SARSA as a ROS node on the other end of the topics. The learning curve must
# equal that of the same experiment with the agent in-process.
#   ros_loop_test.sh ROSMASTER GRLD GRL_ROS_AGENT SOURCE_DIR
set -euo pipefail
rosmaster=$1 grld=$2 node=$3 src=$4
dir=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$dir"
}
trap cleanup EXIT

py=/usr/bin/python3; [ -x "$py" ] || py=python3
port=$("$py" -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOSTNAME=127.0.0.1 ROS_HOME=$dir/ros ROS_LOG_DIR=$dir/ros
"$rosmaster" --core -p "$port" >"$dir/master.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  "$py" -c "import socket,sys; s=socket.socket(); sys.exit(s.connect_ex(('127.0.0.1',$port)))" && break
  sleep 0.1
done

trials=30
cat >"$dir/env.yaml" <<YAML
experiment:
  type: experiment/online_learning
  trials: $trials
  output: $dir/remote
  environment:
    type: environment/modeled
    model: {type: model/dynamical, control_step: 0.03, integration_steps: 5, dynamics: {type: dynamics/pendulum}}
    task: {type: task/pendulum/swingup, timeout: 2.99, randomization: 0}
  agent:
    type: agent/communicator
    communicator: {type: communicator/ros, publish: /grl/observation, subscribe: /grl/action, timeout: 10}
YAML
# The node's agent sits at experiment/agent, as in the local run, so both draw the same random
# numbers.
sed -e 's#^agent:#experiment:\n  agent:#' -e '/^experiment:/!s#^  #    #' -e 's#: agent/policy#: experiment/agent/policy#' \
  "$src/cfg/matlab/sarsa.yaml" | grep -v '^#' >"$dir/agent.yaml"
cat >>"$dir/agent.yaml" <<YAML
communicator: {type: communicator/ros, publish: /grl/action, subscribe: /grl/observation, timeout: 3}
YAML

"$node" -s 4 "$dir/agent.yaml" >"$dir/node.log" 2>&1 &
node_pid=$!
pids+=($node_pid)
"$grld" -q -s 4 "$dir/env.yaml" >"$dir/grld.log" 2>&1 || { cat "$dir/grld.log" "$dir/node.log"; exit 1; }
wait "$node_pid" || { echo "grl_ros_agent failed"; cat "$dir/node.log"; exit 1; }
cat "$dir/node.log"

# The same experiment with the agent in-process.
{
  sed -n '1,/^  agent:/p' "$dir/env.yaml" | sed -e '$d' -e "s#$dir/remote#$dir/local#"
  sed -n '/^  agent:/,$p' "$dir/agent.yaml" | grep -v '^communicator'
} >"$dir/local.yaml"
"$grld" -q -s 4 "$dir/local.yaml" >"$dir/local.log" 2>&1 || { cat "$dir/local.log"; exit 1; }

remote=$(grep -v '^#' "$dir"/remote-0.txt | awk '{print $1, $2, $3}')
local=$(grep -v '^#' "$dir"/local-0.txt | awk '{print $1, $2, $3}')
lines=$(echo "$remote" | wc -l)
if [ "$lines" -ne "$trials" ] || [ "$remote" != "$local" ]; then
  echo "curves differ (remote left, local right):"
  diff <(echo "$remote") <(echo "$local") || true
  exit 1
fi
echo "ROS: $trials episodes through grl_ros_agent equal the in-process run"
echo "$remote" | sed -n '1p;$p'
