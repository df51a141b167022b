-- Pendulum swing-up written as a Lua task (task/lua; docs/lua.md). It reproduces
-- task/pendulum/swingup exactly: use it with model/dynamical and dynamics/pendulum, whose state
-- is {theta, omega, t} with theta = 0 upright.
-- Parameters may be set through the task's `options`, e.g. options: "timeout = 4.99".

timeout = timeout or 2.99             -- episode timeout, s
randomization = randomization or 0    -- level of start state randomization in [0, 1]

local pi = math.pi
local max_voltage = 3

observation_min = {0, -12 * pi}
observation_max = {2 * pi, 12 * pi}
action_min = {-max_voltage}
action_max = {max_voltage}
reward_min = -5 * pi * pi - 0.1 * (12 * pi) * (12 * pi) - 9
reward_max = 0

-- Angle wrapped into [0, 2pi).
local function wrap_positive(a)
  a = math.fmod(a, 2 * pi)
  if a < 0 then a = a + 2 * pi end
  if a >= 2 * pi then a = a - 2 * pi end
  return a
end

-- Distance from upright: fmod(|a|, 2pi), minus 2pi if above pi.
local function upright_distance(a)
  a = math.fmod(math.abs(a), 2 * pi)
  if a > pi then a = a - 2 * pi end
  return a
end

-- Start state for an episode; test is 0 for learning episodes.
function start(test)
  local theta = pi
  if test == 0 and randomization > 0 then
    theta = theta + randomization * grl.uniform() * 2 * pi
  end
  return {theta, 0, 0}
end

-- Observation [phi, omega] with phi = pi upright, and the terminal code (1: timeout).
function observe(state)
  local terminal = 0
  if state[3] > timeout then terminal = 1 end
  return {wrap_positive(state[1] + pi), state[2]}, terminal
end

-- The voltage applied to the motor: the action, clipped to the motor's range.
function actuate(state, action)
  return {math.max(-max_voltage, math.min(max_voltage, action[1]))}
end

-- Reward of the transition state --action--> next (action unclipped).
function evaluate(state, action, next)
  local a = upright_distance(next[1])
  local r = -5 * a * a - 0.1 * next[2] * next[2] - action[1] * action[1]
  local dt = next[3] - state[3]
  if dt ~= 1 then r = r * (dt / 0.03) end  -- per-step normalisation to the 0.03 s step
  return r
end

-- The state that gives an observation.
function invert(obs, time)
  return {obs[1] - pi, obs[2], time}
end
