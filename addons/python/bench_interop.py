"""Steps per second of the pendulum through the interoperability layers (docs/performance/interop.md).

    PYTHONPATH=build/release/python /usr/bin/python3 addons/python/bench_interop.py build/release/bin

Measures grl.Environment.step in-process, through environment/rpc to a grld serving the pendulum
with experiment/rpc/environment, and through environment/communicator (ZeroMQ request/reply) to a
grld running the pendulum with agent/communicator. Each figure is the best of 3 runs.
"""
import os
import socket
import subprocess
import sys
import tempfile
import time

import grl

BIN = sys.argv[1] if len(sys.argv) > 1 else "build/release/bin"
PENDULUM = """
    type: environment/modeled
    model: {type: model/dynamical, control_step: 0.03, integration_steps: 5, dynamics: {type: dynamics/pendulum}}
    task: {type: task/pendulum/swingup, timeout: 2.99, randomization: 0}
"""


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def rate(env, steps):
    best = 0.0
    for _ in range(3):
        env.reset()
        n = 0
        t0 = time.perf_counter()
        while n < steps:
            _, _, terminated, truncated, _ = env.step([1.0])
            n += 1
            if terminated or truncated:
                env.reset()
        best = max(best, n / (time.perf_counter() - t0))
    return best


def main():
    tmp = tempfile.mkdtemp()
    local = grl.Environment("environment:" + PENDULUM.replace("\n    ", "\n  "))
    print("in-process grl.Environment.step: %.0f steps/s" % rate(local, 100000))

    port = free_port()
    server_cfg = os.path.join(tmp, "server.yaml")
    with open(server_cfg, "w") as f:
        f.write("experiment:\n  type: experiment/rpc/environment\n  port: %d\n  environment:%s" % (port, PENDULUM))
    server = subprocess.Popen([os.path.join(BIN, "grld"), "-q", server_cfg])
    remote = grl.Environment("environment: {type: environment/rpc, host: 127.0.0.1, port: %d}" % port)
    print("environment/rpc (TCP, loopback):  %.0f steps/s" % rate(remote, 20000))
    remote.close()
    server.wait(10)

    port = free_port()
    peer_cfg = os.path.join(tmp, "peer.yaml")
    with open(peer_cfg, "w") as f:
        f.write("experiment:\n  type: experiment/online_learning\n  environment:%s  agent:\n"
                "    type: agent/communicator\n    communicator: {type: communicator/zeromq/request_reply, "
                "role: ZMQ_REQ, addr: 'tcp://127.0.0.1:%d', timeout: 2}\n" % (PENDULUM, port))
    zmq = grl.Environment("environment: {type: environment/communicator, target_obs_dims: 2, "
                          "target_action_dims: 1, tau: 1, communicator: {type: communicator/zeromq/request_reply, "
                          "role: ZMQ_REP, addr: 'tcp://127.0.0.1:%d', timeout: 5}}" % port)
    peer = subprocess.Popen([os.path.join(BIN, "grld"), "-q", peer_cfg], stderr=subprocess.DEVNULL)
    print("environment/communicator (ZeroMQ REQ/REP, loopback): %.0f steps/s" % rate(zmq, 20000))
    zmq.close()
    peer.kill()
    peer.wait()


if __name__ == "__main__":
    main()
