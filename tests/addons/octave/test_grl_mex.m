% Octave test of the grl_env and grl_agent MEX functions (manual 9), run by ctest as
%   octave-cli --eval "addpath('<build>/matlab'); addpath('tests/addons/octave'); test_grl_mex"
% from the source directory. Exits non-zero on the first failure.
function test_grl_mex()
  env_cfg = 'cfg/matlab/pendulum_swingup.yaml';
  agent_cfg = 'cfg/matlab/sarsa.yaml';
  failures = 0;
  failures += check_errors(env_cfg, agent_cfg);
  failures += check_spec_and_steps(env_cfg);
  failures += check_learning(env_cfg, agent_cfg);
  if failures > 0
    printf('%d failure(s)\n', failures);
    exit(1);
  end
  printf('octave MEX tests: all passed\n');
end

function n = expect_error(expected, f)
  n = 0;
  try
    f();
    printf('FAIL: no error, expected "%s" (%s)\n', expected, func2str(f));
    n = 1;
  catch err
    if isempty(strfind(err.message, expected))
      printf('FAIL: error "%s", expected "%s" (%s)\n', err.message, expected, func2str(f));
      n = 1;
    end
  end
end

function n = expect(cond, what)
  n = 0;
  if ~cond
    printf('FAIL: %s\n', what);
    n = 1;
  end
end

function n = check_errors(env_cfg, agent_cfg)
  n = 0;
  % Calls before init, bad names and bad arguments: errors, never a crash.
  n += expect_error('Missing function name.', @() grl_env());
  n += expect_error('Missing function name.', @() grl_env(3));
  n += expect_error('Not initialized.', @() grl_env('start'));
  n += expect_error('Not initialized.', @() grl_env('step', 0));
  n += expect_error('Unknown command.', @() grl_env('strat'));
  n += expect_error('no-such-file.yaml', @() grl_env('init', 'no-such-file.yaml'));
  n += expect_error('Configuration file does not specify a valid environment.', @() grl_env('init', agent_cfg));
  n += expect_error('Missing function name.', @() grl_agent());
  n += expect_error('Not initialized.', @() grl_agent('start', [0 0]));
  n += expect_error('Unknown command.', @() grl_agent('begin', [0 0]));
  n += expect_error('Configuration file does not specify a valid agent.', @() grl_agent('init', env_cfg));
  % A configuration error names the configuration path.
  bad = [tempname() '.yaml'];
  fid = fopen(bad, 'w');
  fprintf(fid, 'environment:\n  type: environment/modeled\n  model:\n    type: model/dynamical\n    control_step: -1\n    dynamics:\n      type: dynamics/pendulum\n  task:\n    type: task/pendulum/swingup\n');
  fclose(fid);
  n += expect_error('environment/model', @() grl_env('init', bad));
  delete(bad);

  spec = grl_env('init', env_cfg);
  n += expect_error('Already initialized.', @() grl_env('init', env_cfg));
  n += expect_error('Already initialized.', @() grl_env(env_cfg));
  n += expect_error('Environment not started.', @() grl_env('step', 0));
  o = grl_env('start');
  n += expect_error('Missing action.', @() grl_env('step'));
  n += expect_error('Invalid action size.', @() grl_env('step', [1 2]));
  n += expect_error('Invalid action size.', @() grl_env('step', []));
  n += expect_error('Invalid action.', @() grl_env('step', 'a'));
  n += expect_error('Invalid action.', @() grl_env('step', int32(1)));
  n += expect_error('Invalid action.', @() grl_env('step', 1+2i));
  n += expect_error('Invalid action.', @() grl_env('step', eye(2)));
  n += expect_error('Too many input arguments.', @() grl_env('step', 0, 1));
  [o, r, t, d] = grl_env('step', 0);   % still usable after the errors
  n += expect(numel(o) == 2 && t == 0, 'step after errors');
  grl_env('fini');
  n += expect_error('Not initialized.', @() grl_env('start'));

  grl_agent('init', agent_cfg);
  n += expect_error('Already initialized.', @() grl_agent('init', agent_cfg));
  n += expect_error('Agent not started.', @() grl_agent('step', 1, 0, [0 0]));
  n += expect_error('Missing state.', @() grl_agent('start'));
  a = grl_agent('start', [pi 0]);
  n += expect(numel(a) == 1 && abs(a) <= 3, 'agent start gives an action in [-3, 3]');
  n += expect_error('Missing tau.', @() grl_agent('step'));
  n += expect_error('Missing reward.', @() grl_agent('step', 1));
  n += expect_error('Missing state.', @() grl_agent('step', 1, 0));
  n += expect_error('Invalid tau.', @() grl_agent('step', [1 1], 0, [0 0]));
  n += expect_error('Invalid reward.', @() grl_agent('step', 1, 'x', [0 0]));
  n += expect_error('Invalid state size.', @() grl_agent('step', 1, 0, [0 0 0]));
  n += expect_error('Invalid state.', @() grl_agent('step', 1, 0, {1, 2}));
  a = grl_agent('step', 1, -1, [pi 0.1]);
  grl_agent('end', 1, 0);
  n += expect_error('Agent not started.', @() grl_agent('step', 1, 0, [0 0]));
  grl_agent('fini');
  n += expect_error('Not initialized.', @() grl_agent('start', [0 0]));
end

function n = check_spec_and_steps(env_cfg)
  n = 0;
  spec = grl_env(env_cfg);          % the manual's form
  n += expect(isstruct(spec), 'spec is a struct');
  n += expect(spec.observation_dims == 2 && spec.action_dims == 1, 'spec dims');
  n += expect(isequal(size(spec.observation_min), [1 2]), 'observation_min is a 1x2 row');
  n += expect(abs(spec.observation_max(1) - 2*pi) < 1e-12 && abs(spec.observation_max(2) - 12*pi) < 1e-12, 'observation_max');
  n += expect(spec.action_min == -3 && spec.action_max == 3, 'action range');
  n += expect(spec.reward_min < spec.reward_max, 'reward range');
  o = grl_env('start');
  n += expect(isequal(size(o), [1 2]) && isequal(o, grl_env('start')), 'start observation: a 1x2 row, the same every episode');
  steps = 0;
  t = 0;
  while t == 0
    [o, r, t, d] = grl_env('step', 3);
    steps += 1;
  end
  n += expect(steps == 100 && t == 1 && d == 1, sprintf('timeout after 100 steps (got %d steps, t=%d)', steps, t));
  n += expect_error('Environment not started.', @() grl_env('step', 0));
  grl_env('fini');
end

function n = check_learning(env_cfg, agent_cfg)
  % The full loop of manual 9 on the pendulum: returns improve.
  n = 0;
  spec = grl_env('init', env_cfg);
  grl_agent('init', agent_cfg);
  episodes = 300;
  returns = zeros(1, episodes);
  for e = 1:episodes
    o = grl_env('start');
    a = grl_agent('start', o);
    t = 0;
    total = 0;
    while t == 0
      [o, r, t, d] = grl_env('step', a);
      total += r;
      if t == 2
        grl_agent('end', d, r, o);
      else
        a = grl_agent('step', d, r, o);
      end
    end
    returns(e) = total;
  end
  grl_agent('fini');
  grl_env('fini');
  first = mean(returns(1:30));
  last = mean(returns(end-29:end));
  printf('pendulum SARSA through the MEX: mean return of the first 30 episodes %.1f, of the last 30 %.1f\n', first, last);
  n += expect(last > first + 200, 'the return improves by more than 200');
end
