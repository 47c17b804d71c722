#!/usr/bin/env python3
# Writes the boundary-value seeds of the fuzz corpora (issue 22): for every numeric
# rule of the reader, a value just inside and one just outside its domain (and
# the extremes of doubles), each as an input of fuzz_scenario (a configs/ file,
# "#--set", the overrides), fuzz_sweep or fuzz_states, named by its SHA-1 like
# libFuzzer names its inputs. A hidden file, so the replays skip it.
#   /usr/bin/python3 tests/fuzz/corpus/.boundary_seeds.py .   (from the repository root)
import hashlib, math, os, sys
root = sys.argv[1]
def read(p): return open(os.path.join(root, p)).read()
fig2 = read('configs/paper/fig2_homrcbf.yaml')
attack = read('configs/examples/estimation_attack.yaml')
fig4a = read('configs/paper/fig4a_bound_map.yaml')

def nextafter(x, toward):
    return math.nextafter(x, toward)
def r(x): return repr(float(x))
MAX = '1.7976931348623157e308'
TINY = '5e-324'
two54 = 2.0**-54
scen = []
def add(doc, *sets):
    scen.append(doc + ('' if doc.endswith('\n') else '\n') + '#--set\n' + '\n'.join(sets) + '\n')

positive = ['simulation.duration', 'simulation.control_period', 'simulation.rel_tol',
            'simulation.abs_tol', 'obstacles.0.radius', 'controller.goal_tolerance',
            'controller.approach_distance', 'controller.k_speed', 'controller.k_heading',
            'controller.step', 'controller.max_time', 'controller.tolerance',
            'controller.clf_qp.rate', 'controller.clf_qp.input_weight',
            'controller.clf_qp.slack_weight', 'filter.tolerance', 'filter.issf.epsilon',
            'filter.tissf.eps0', 'filter.trcbf.eps0', 'filter.class_k.penalty']
for k in positive:
    for v in ['0', '-0.0', TINY, MAX]:
        add(fig2, f'{k}={v}')
nonneg = ['controller.speed_ref', 'controller.weights.goal', 'controller.weights.speed',
          'controller.weights.terminal', 'filter.tissf.beta', 'filter.rcbf.k1', 'filter.rcbf.k2',
          'filter.trcbf.k1', 'filter.trcbf.k2', 'filter.trcbf.beta', 'filter.epsilon',
          'filter.lipschitz.l_sum', 'filter.lipschitz.l_g']
for k in nonneg:
    for v in ['-5e-324', '0', TINY, MAX]:
        add(fig2, f'{k}={v}')
for v in ['0.9999999999999999', '1', MAX]:
    add(fig2, f'filter.lipschitz.safety_factor={v}')
for v in ['0.9999999999999999', '1', MAX]:
    add(fig2, 'filter.class_k.type=power', f'filter.class_k.exponent={v}')
add(fig2, 'filter.lipschitz.mode=manual', 'filter.lipschitz.l_sum=0', 'filter.lipschitz.l_g=0')
# integer rules: below, at and above each end
ints = {'controller.horizon': (1, 1000), 'controller.max_iterations': (1, 1000000),
        'filter.max_iterations': (1, 1000000), 'filter.lipschitz.samples': (1, 1000000),
        'simulation.max_internal_steps': (1, 100000000)}
for k, (lo, hi) in ints.items():
    for v in [lo - 1, lo, hi, hi + 1, 2**31, 2**63]:
        add(fig2, f'{k}={v}')
# control steps: duration / control_period <= 1e7
add(fig2, 'simulation.duration=500000', 'simulation.control_period=0.05')
add(fig2, 'simulation.duration=500000.05', 'simulation.control_period=0.05')
add(fig2, 'simulation.duration=0.05', 'simulation.control_period=0.05')
add(fig2, 'simulation.duration=0.049999999999999996', 'simulation.control_period=0.05')
# A7: the inflated filter's shift eps (2 D + eps) and the chain of h - c
for v in ['1e155', '1.4e154', '1.3e154', '1e154', '1e150', MAX]:
    add(fig2, 'filter.type=inflated', f'filter.epsilon={v}')
    add(fig2, 'filter.type=inflated', f'filter.epsilon={v}', 'filter.allow_unsafe_start=true')
add(fig2, 'filter.type=inflated', 'filter.epsilon=1e150', 'filter.allow_unsafe_start=true',
    'filter.class_k.type=power', 'filter.class_k.exponent=3')
add(fig2, 'obstacles=[]', 'barriers=[{type: ellipse, center: [10, 12], semi_axes: [1e-300, 2]}]',
    'filter.type=inflated', 'filter.epsilon=1')
add(fig2, 'obstacles=[]', 'barriers=[{type: ellipse, center: [10, 12], semi_axes: [5e-324, 2]}]',
    'filter.type=inflated', 'filter.epsilon=5e-324')
# A6: the false-alarm rates (detector and attacker)
rates = [TINY, '1e-17', r(two54), r(nextafter(two54, 1.0)), '1e-16', '0.9999999999999999', '1', '0']
for v in rates:
    add(attack, f'estimator.false_alarm_rate={v}')
    add(attack, f'sensing.attack.false_alarm_rate={v}')
for v in ['0', '1', '1000', '1001']:
    add(attack, f'sensing.attack.measurement={v}')
for v in ['0', '1', '1000000', '1000001']:
    add(attack, f'sensing.measurements.0.every={v}')
for v in ['0', TINY, MAX]:
    add(attack, f'sensing.measurements.0.noise_std={v}')
    add(attack, f'estimator.initial_std.x={v}')
    add(attack, 'filter.epsilon={from: covariance, sigma: %s}' % v)
for v in ['-5e-324', '0', MAX]:
    add(attack, f'sensing.attack.magnitude={v}')
    add(attack, f'sensing.attack.start={v}')
    add(attack, f'estimator.process_noise_std.x={v}')
# ukf: alpha^2 (n + kappa) > 0, n = 4
for v in ['-4', '-3.9999999999999996', '0', MAX, '-' + MAX]:
    add(attack, 'estimator.type=ukf', f'estimator.ukf.kappa={v}')
for v in ['0', TINY, MAX]:
    add(attack, 'estimator.type=ukf', f'estimator.ukf.alpha={v}')
for v in ['-5e-324', '0', MAX]:
    add(attack, 'estimator.type=ukf', f'estimator.ukf.beta={v}')
# bound_map: count 1..100000, cells <= 1e7, eps_tolerance >= eps_max 2^-52
for v in ['0', '1', '100000', '100001']:
    add(fig4a, f'bound_map.x=[0.0, 20.0, {v}]')
add(fig4a, 'bound_map.x=[0.0, 20.0, 100000]', 'bound_map.y=[2.0, 22.0, 100]')
add(fig4a, 'bound_map.x=[0.0, 20.0, 100000]', 'bound_map.y=[2.0, 22.0, 101]')
add(fig4a, 'bound_map.x=[1.0, 1.0, 2]')
add(fig4a, 'bound_map.x=[1.0, 1.0, 1]')
for tol in [r(10.0 * 2.0**-52), r(nextafter(10.0 * 2.0**-52, 0.0))]:
    add(fig4a, f'bound_map.eps_tolerance={tol}')
for v in ['0', TINY, MAX]:
    add(fig4a, f'bound_map.eps_max={v}')
# the model's parameters and the rules on lists
add(fig2, 'filter.error_components=[]')
add(fig2, 'filter.class_k.penalty=[]')
add(fig2, 'filter.class_k.penalty=[1.5, 0]')
add(fig2, 'input_bounds.a=[5e-324, 0]')
add(fig2, 'input_bounds.a=[0, 0]')
add(fig2, 'sensing.seed=18446744073709551615')
add(fig2, 'sensing.seed=18446744073709551616')
add(fig2, 'sensing.seed=-1')

sweeps = []
for v in ['0', '1', '10000000', '10000001', '2147483648', '99999999999999999999999', '-1', '1.5']:
    sweeps.append(f'base: fig2.yaml\nseeds: {v}\n')
for v in ['0', '18446744073709551615', '18446744073709551616', '-1']:
    sweeps.append(f'base: fig2.yaml\nseed: {v}\n')
sweeps.append('base: fig2.yaml\ngrid: {filter.type: [inflated], filter.epsilon: [1e155, 1e154]}\n'
              'set: {filter.allow_unsafe_start: true}\n')
sweeps.append('base: fig2.yaml\ngrid: {estimator.false_alarm_rate: [1e-17]}\n')
sweeps.append('base: fig2.yaml\ngrid: {filter.epsilon: [0, 5e-324, %s]}\nseeds: 2\n' % MAX)

states = []
head = 'x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega\n'
for v in [MAX, '-' + MAX, '1.8e308', TINY, '2.4e-324', '-0', '0x1p-1074', '1e-400']:
    states.append(head + f'{v},10,2,0,0,0\n')

def write(folder, texts):
    os.makedirs(folder, exist_ok=True)
    n = 0
    for t in texts:
        b = t.encode()
        name = hashlib.sha1(b).hexdigest()
        p = os.path.join(folder, name)
        if not os.path.exists(p):
            open(p, 'wb').write(b)
            n += 1
    print(folder, len(texts), 'inputs,', n, 'new')
write(os.path.join(root, 'tests/fuzz/corpus/scenario'), scen)
write(os.path.join(root, 'tests/fuzz/corpus/sweep'), sweeps)
write(os.path.join(root, 'tests/fuzz/corpus/states'), states)
