"""The SSP 1.0 package of the missile and four wings
(examples/ssp/missile_ssp.py) in libcosim, in fmpy's SSP support and as an
fmpy container FMU: the same results within stated tolerances.

- libcosim and fmpy (fmpy.ssp reads the SSD, FMU2Slave runs it in the same
  order as libcosim, at libcosim's communication points) are the same
  scheme: they agree bit for bit, with the aeroelastic model on too. (They
  differed by 2.8e-4 m in altitude while the wing's outputs in
  initialization mode, which this loop transfers, lacked the aeroelastic
  model's feedthrough that libcosim reads after exitInitializationMode,
  issue 6; and by 1e-12 m while this loop stepped by `step` where libcosim
  steps by the difference of its communication points, a few ulps off.)
- fmpy's own simulate_ssp cannot run the package (see that test).
- The container FMU transfers and samples in its own order: trajectory and
  angles agree to 1e-3 (m, m/s, rad), the loads, which jump at the lock
  impacts, in their time integral to 1 %.
"""

import shutil
import sys

import numpy as np
import pytest

from conftest import REPO

pytest.importorskip("libcosimpy")
sys.path.insert(0, str(REPO / "examples" / "ssp"))
import missile_ssp  # noqa: E402

STOP, STEP = 0.3, 1e-3
LOADS = [key for key in missile_ssp.RECORDED if "force" in key[1]]
MOTION = [key for key in missile_ssp.RECORDED if key not in LOADS]


@pytest.fixture(scope="module")
def package(tmp_path_factory, fmu_path):
    missile = REPO / "build" / "Missile6Dof.fmu"
    if not missile.is_file():
        pytest.fail(f"{missile} not found: run scripts/test.sh (it packages Missile6Dof.fmu)")
    out = tmp_path_factory.mktemp("ssp")
    folder, archive = missile_ssp.make_ssp(missile, fmu_path, out, STOP)
    return missile, fmu_path, out, folder, archive


@pytest.fixture(scope="module")
def libcosim_run(package):
    return missile_ssp.run_libcosim(package[3], STOP, STEP)


def test_the_package_is_an_ssp_with_both_fmus(package):
    import zipfile

    from fmpy.ssp.ssd import read_ssd

    names = zipfile.ZipFile(package[4]).namelist()
    assert {"SystemStructure.ssd", "resources/Missile6Dof.fmu", "resources/FoldingWing.fmu"} <= set(names)
    ssd = read_ssd(str(package[4]))  # fmpy checks it against the SSP 1.0 schema
    assert sorted(e.name for e in ssd.system.elements) == ["missile", "wing0", "wing1", "wing2", "wing3"]
    assert len(ssd.system.connections) == 4 * (10 + 6)


def test_libcosim_deploys_the_four_wings(libcosim_run):
    times, series = libcosim_run
    for i in range(4):
        assert abs(np.degrees(series[(f"wing{i}", "theta1")][-1]) - 119.5) < 1e-6
        assert abs(np.degrees(series[(f"wing{i}", "phi")][-1]) - 180.0) < 1e-6
    # The bound initial.alpha reached the missile: it starts at 0.05 rad.
    assert abs(series[("missile", "alpha")][0] - 0.05) < 2e-3


def test_libcosim_and_fmpy_agree_bit_for_bit(package, libcosim_run):
    fmpy_run = missile_ssp.run_fmpy(package[4], STOP, STEP)
    assert np.array_equal(libcosim_run[0], fmpy_run[0])
    for key in missile_ssp.RECORDED:
        a, b = libcosim_run[1][key], fmpy_run[1][key]
        assert np.array_equal(a, b), f"{key}: libcosim and fmpy differ by {np.max(np.abs(a - b))}"


def test_fmpy_simulate_ssp_gives_the_wings_sound_speed_zero_at_the_first_step(package, capfd):
    """fmpy's own SSP master, fmpy.ssp.simulate_ssp, sets every connector
    to 0.0 and sets the inputs from them before the first doStep, and no
    SSD feature it reads changes that (missile_ssp.run_fmpy gives the
    lines of fmpy): the wing refuses sound_speed = 0 and the run stops.
    Should a later fmpy start the connectors at the outputs' values, this
    fails: then add simulate_ssp to the agreement tests."""
    from fmpy.ssp.simulation import simulate_ssp

    with pytest.raises(Exception, match="fmi2SetReal"):
        simulate_ssp(str(package[4]), stop_time=2 * STEP, step_size=STEP)
    assert "sound_speed = 0 is outside its range [1, 2000]" in capfd.readouterr().out


def test_the_container_fmu_agrees_with_libcosim(package, libcosim_run):
    container = missile_ssp.make_container(package[0], package[1], package[2] / "container.fmu", STEP)
    run = missile_ssp.run_container(container, STOP, STEP)
    worst = missile_ssp.differences(libcosim_run, run)
    for key in MOTION:
        assert worst[key] < 1e-3, f"{key}: the container differs from libcosim by {worst[key]}"
    times, series = libcosim_run
    for key in LOADS:
        a = np.trapezoid(series[key], times)
        b = np.trapezoid(np.interp(times, run[0], run[1][key]), times)
        assert abs(a - b) <= 0.01 * abs(a) + 1e-3, f"{key}: impulse {a} vs {b}"


def test_omsimulator_where_it_is_installed(package):
    if shutil.which("OMSimulator") is None:
        try:
            import OMSimulator  # noqa: F401
        except ImportError:
            pytest.skip("OMSimulator is not installed (neither the binary nor the Python module)")
    pytest.skip("OMSimulator found, but this project has no run script for it yet")
