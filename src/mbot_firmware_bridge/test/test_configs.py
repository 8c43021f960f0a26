"""Every shipped config YAML parses, the calibration files are valid calibrations, and every
parameter in a config file is documented in the package README (no roscore needed)."""
import glob
import os

import yaml

PKG = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..')


def configs():
    return sorted(glob.glob(os.path.join(PKG, 'config', '*.yaml')))


def flat_keys(d, prefix=''):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from flat_keys(v, prefix + k + '/')
        else:
            yield prefix + k


def test_every_config_parses():
    assert len(configs()) >= 5
    for path in configs():
        with open(path) as f:
            data = yaml.safe_load(f)
        assert isinstance(data, dict) and data, path


def test_calibrations_are_valid():
    for path in configs():
        if not os.path.basename(path).startswith('calibration_'):
            continue
        with open(path) as f:
            c = yaml.safe_load(f)
        for key in ('motor_polarity', 'encoder_polarity', 'slope_pos', 'intercept_pos',
                    'slope_neg', 'intercept_neg'):
            assert len(c[key]) == 2, (path, key)
        for i in range(2):
            assert c['motor_polarity'][i] in (1, -1) and c['encoder_polarity'][i] in (1, -1)
            assert c['slope_pos'][i] > 0 and c['slope_neg'][i] > 0
            assert c['intercept_pos'][i] >= 0 >= c['intercept_neg'][i]
    with open(os.path.join(PKG, 'config', 'calibration_robot.yaml')) as f:
        robot = yaml.safe_load(f)
    assert robot['motor_polarity'][1] == -1 and robot['encoder_polarity'][1] == -1


def test_every_parameter_is_documented():
    with open(os.path.join(PKG, 'README.md')) as f:
        readme = f.read()
    for path in configs():
        if os.path.basename(path).startswith('calibration_'):
            continue
        with open(path) as f:
            data = yaml.safe_load(f)
        for key in flat_keys(data):
            assert '| `%s` |' % key in readme, '%s: ~%s not in the README\'s parameter tables' % (path, key)
