"""Tests of the grl Python module (run by ctest with PYTHONPATH=<build>/python)."""
import os
import subprocess
import unittest

import numpy as np

import grl

SOURCE = os.environ.get("GRL_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..", ".."))
BIN = os.environ.get("GRL_BIN_DIR", "")
ENV_CFG = os.path.join(SOURCE, "cfg", "matlab", "pendulum_swingup.yaml")
AGENT_CFG = os.path.join(SOURCE, "cfg", "matlab", "sarsa.yaml")
EXPERIMENT_CFG = os.path.join(SOURCE, "cfg", "pendulum", "sarsa_tc.yaml")


def read(path):
    with open(path) as f:
        return f.read()


class EnvironmentTest(unittest.TestCase):
    def test_spaces_come_from_the_task(self):
        env = grl.Environment(ENV_CFG)
        self.assertEqual(env.observation_space.shape, (2,))
        np.testing.assert_allclose(env.observation_space.low, [0, -12 * np.pi])
        np.testing.assert_allclose(env.observation_space.high, [2 * np.pi, 12 * np.pi])
        self.assertEqual(env.action_space.shape, (1,))
        np.testing.assert_array_equal(env.action_space.low, [-3])
        np.testing.assert_array_equal(env.action_space.high, [3])
        self.assertTrue(env.action_space.contains([0.5]))
        self.assertFalse(env.action_space.contains([4.0]))
        self.assertEqual(env.action_space.dtype, np.float64)

    def test_gymnasium_conventions(self):
        env = grl.Environment(ENV_CFG)
        obs, info = env.reset()
        self.assertIsInstance(obs, np.ndarray)
        self.assertEqual(obs.dtype, np.float64)
        self.assertIsInstance(info, dict)
        self.assertEqual(obs.shape, (2,))
        steps = 0
        while True:
            obs, reward, terminated, truncated, info = env.step(np.array([3.0]))
            steps += 1
            self.assertIsInstance(reward, float)
            if terminated or truncated:
                break
        self.assertEqual(steps, 100)  # 2.99 s of 0.03 s steps: a timeout
        self.assertTrue(truncated)
        self.assertFalse(terminated)
        self.assertEqual(info["tau"], 1.0)
        with self.assertRaises(ValueError):
            env.step([0.0])  # the episode is over
        env.reset()
        with self.assertRaises(ValueError):
            env.step([1.0, 2.0])

    def test_timeout_is_truncated_not_terminated(self):
        env = grl.Environment(ENV_CFG, overrides={"environment/task/timeout": "0.05"})
        env.reset()
        _, _, terminated, truncated, _ = env.step([0.0])
        self.assertFalse(truncated)
        _, _, terminated, truncated, _ = env.step([0.0])
        self.assertTrue(truncated)
        self.assertFalse(terminated)

    def test_stepping_matches_the_cpp_environment_exactly(self):
        actions = [3.0, -3.0, 0.0, 1.5, 3.0, 3.0, -0.25] * 20
        out = subprocess.run([os.path.join(BIN, "grl_env_trace"), ENV_CFG, "0"] + [repr(a) for a in actions],
                             check=True, capture_output=True, text=True).stdout.splitlines()
        env = grl.Environment(ENV_CFG)
        obs, _ = env.reset()
        self.assertEqual([float(x) for x in out[0].split()], list(obs))
        for line, a in zip(out[1:], actions):
            fields = line.split()
            obs, reward, terminated, truncated, info = env.step([a])
            self.assertEqual([float(x) for x in fields[:2]], list(obs))
            self.assertEqual(float(fields[2]), reward)
            self.assertEqual(int(fields[3]), 2 if terminated else 1 if truncated else 0)
            self.assertEqual(float(fields[4]), info["tau"])
        self.assertEqual(len(out), 101)

    def test_yaml_text_and_full_experiments_are_accepted(self):
        text = read(ENV_CFG)
        env = grl.Environment(text)
        self.assertEqual(env.path, "environment")
        env = grl.Environment(EXPERIMENT_CFG, overrides={"experiment/output": "''"})
        self.assertEqual(env.path, "experiment/environment")
        self.assertEqual(env.observation_space.shape, (2,))

    def test_environment_without_ranges_has_no_spaces(self):
        env = grl.Environment("environment: {type: environment/rpc, port: 1, timeout: 0.1}")
        self.assertIsNone(env.observation_space)
        self.assertIsNone(env.action_space)
        with self.assertRaises(grl.Error) as cm:
            env.reset()  # nobody serves port 1
        self.assertIn("cannot connect", str(cm.exception))

    def test_reset_with_a_seed_rebuilds_reproducibly(self):
        overrides = {"environment/task/randomization": "1"}
        env = grl.Environment(ENV_CFG, overrides=overrides)
        a, _ = env.reset(seed=5)
        b, _ = env.reset(seed=6)
        c, _ = env.reset(seed=5)
        np.testing.assert_array_equal(a, c)
        self.assertFalse(np.array_equal(a, b))

    def test_configuration_errors_carry_the_path(self):
        with self.assertRaises(grl.ConfigError) as cm:
            grl.Environment(read(ENV_CFG).replace("control_step: 0.03", "control_step: -1"))
        self.assertIn("environment/model", str(cm.exception))
        self.assertTrue(cm.exception.path.startswith("environment/model"), cm.exception.path)
        with self.assertRaises(grl.ConfigError) as cm:
            grl.Environment(read(ENV_CFG).replace("dynamics/pendulum", "dynamics/pendulm"))
        self.assertIn("environment/model/dynamics", str(cm.exception))
        with self.assertRaises(grl.ConfigError):
            grl.Environment(AGENT_CFG)  # no environment in there
        with self.assertRaises(grl.ConfigError):
            grl.Environment("no-such-file.yaml")
        self.assertTrue(issubclass(grl.ConfigError, grl.Error))


class AgentTest(unittest.TestCase):
    def test_agent_protocol(self):
        agent = grl.Agent(AGENT_CFG)
        a = agent.start(np.array([np.pi, 0.0]))
        self.assertEqual(a.shape, (1,))
        self.assertIn(a[0], (-3.0, 0.0, 3.0))
        a = agent.step([np.pi, 0.1], -1.0)
        self.assertIn(a[0], (-3.0, 0.0, 3.0))
        agent.end(10.0)
        with self.assertRaises(ValueError):
            agent.step([np.pi, 0.1], -1.0)

    def test_sarsa_driven_from_python_learns_the_pendulum(self):
        env = grl.Environment(ENV_CFG)
        agent = grl.Agent(AGENT_CFG, seed=1)
        returns = []
        for _ in range(300):
            obs, _ = env.reset()
            action = agent.start(obs)
            total = 0.0
            while True:
                obs, reward, terminated, truncated, info = env.step(action)
                total += reward
                if terminated:
                    agent.end(reward, obs, info["tau"])
                    break
                action = agent.step(obs, reward, info["tau"])
                if truncated:
                    break
            returns.append(total)
        first, last = np.mean(returns[:30]), np.mean(returns[-30:])
        print("pendulum SARSA from Python: first 30 episodes %.1f, last 30 %.1f" % (first, last))
        self.assertGreater(last, first + 200)


class ExperimentTest(unittest.TestCase):
    def test_run_returns_the_learning_curve(self):
        exp = grl.Experiment(EXPERIMENT_CFG, seed=2,
                             overrides={"experiment/output": "''", "experiment/trials": "22"})
        curve = exp.run()
        self.assertIsInstance(curve, np.ndarray)
        self.assertEqual(curve.shape, (2,))  # one test episode after every 10 learning episodes
        self.assertTrue(np.all(np.isfinite(curve)))
        again = grl.Experiment(EXPERIMENT_CFG, seed=2,
                               overrides={"experiment/output": "''", "experiment/trials": "22"}).run()
        np.testing.assert_array_equal(curve, again)

    def test_catalogue(self):
        cat = grl.catalogue()
        self.assertIn("agent/td", cat)
        sarsa = cat["predictor/sarsa"]
        self.assertIn("description", sarsa)
        params = {p["name"]: p for p in sarsa["parameters"]}
        self.assertEqual(params["alpha"]["default"], 0.2)
        self.assertEqual(params["alpha"]["kind"], "double")
        self.assertIn("predictor/critic/sarsa", sarsa["aliases"])
        for name, entry in cat.items():
            self.assertIsInstance(entry["parameters"], list, name)


if __name__ == "__main__":
    unittest.main()
