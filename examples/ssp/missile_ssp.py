"""The missile and its four folding wings as an SSP 1.0 package, and the
same system run by three masters: libcosim (libcosimpy), fmpy's SSP
reader with its FMU2Slave, and an fmpy container FMU.

    python examples/ssp/missile_ssp.py --missile build/Missile6Dof.fmu \\
        --wing build/FoldingWing.fmu --out build/ssp

writes build/ssp/MissileWithWings.ssp (SystemStructure.ssd plus both FMUs
in resources/), runs it in each master and prints the largest differences.

The system: component `missile` (Missile6Dof.fmu) and `wing0` .. `wing3`
(four instances of FoldingWing.fmu). Fin i's wing takes V, rho,
sound_speed, fin{i}.alpha, fin{i}.accel_* and fin{i}.omega_* from the
missile; the missile takes the wing's root.force_* and root.moment_* as
fin{i}.force_* and fin{i}.moment_* (foldingwing::cosim documents the frames).
A parameter binding sets the missile's initial.alpha, so that the wings open
into an incidence.
"""

import argparse
import pathlib
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

TO_WING = [("V", "V"), ("rho", "rho"), ("sound_speed", "sound_speed"), ("alpha", "fin{i}.alpha")] + [
    (f"body.{q}_{c}", f"fin{{i}}.{q}_{c}") for q in ("accel", "omega") for c in "xyz"
]
TO_MISSILE = [(f"root.{q}_{c}", f"fin{{i}}.{q}_{c}") for q in ("force", "moment") for c in "xyz"]

#: What the comparisons record: (component, variable).
RECORDED = [("missile", n) for n in ("altitude", "V", "alpha", "attitude.pitch", "fins.force_x")] + [
    (f"wing{i}", n) for i in range(4) for n in ("theta1", "phi", "root.force_y")
]

#: The missile's parameters the SSP binds.
MISSILE_PARAMETERS = {"initial.alpha": 0.05}

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"


def connections():
    """(start element, start connector, end element, end connector)."""
    out = []
    for i in range(4):
        for w, m in TO_WING:
            out.append(("missile", m.format(i=i), f"wing{i}", w))
        for w, m in TO_MISSILE:
            out.append((f"wing{i}", w, "missile", m.format(i=i)))
    return out


def system_structure(stop_time):
    """The text of SystemStructure.ssd."""
    ET.register_namespace("ssd", SSD)
    ET.register_namespace("ssc", SSC)
    ET.register_namespace("ssv", SSV)
    root = ET.Element(f"{{{SSD}}}SystemStructureDescription", version="1.0", name="MissileWithWings")
    system = ET.SubElement(root, f"{{{SSD}}}System", name="MissileWithWings")
    elements = ET.SubElement(system, f"{{{SSD}}}Elements")
    links = connections()

    def component(name, source, parameters=None):
        c = ET.SubElement(elements, f"{{{SSD}}}Component", name=name,
                          type="application/x-fmu-sharedlibrary", source=source)
        conns = ET.SubElement(c, f"{{{SSD}}}Connectors")
        seen = set()
        for a, ac, b, bc in links:
            for element, connector, kind in ((a, ac, "output"), (b, bc, "input")):
                if element == name and connector not in seen:
                    seen.add(connector)
                    k = ET.SubElement(conns, f"{{{SSD}}}Connector", name=connector, kind=kind)
                    ET.SubElement(k, f"{{{SSC}}}Real")
        if parameters:
            bindings = ET.SubElement(c, f"{{{SSD}}}ParameterBindings")
            binding = ET.SubElement(bindings, f"{{{SSD}}}ParameterBinding")
            values = ET.SubElement(binding, f"{{{SSD}}}ParameterValues")
            pset = ET.SubElement(values, f"{{{SSV}}}ParameterSet", version="1.0", name=f"{name}-parameters")
            params = ET.SubElement(pset, f"{{{SSV}}}Parameters")
            for pname, value in parameters.items():
                p = ET.SubElement(params, f"{{{SSV}}}Parameter", name=pname)
                ET.SubElement(p, f"{{{SSV}}}Real", value=repr(float(value)))

    component("missile", "resources/Missile6Dof.fmu", MISSILE_PARAMETERS)
    for i in range(4):
        component(f"wing{i}", "resources/FoldingWing.fmu")
    conns = ET.SubElement(system, f"{{{SSD}}}Connections")
    for a, ac, b, bc in links:
        ET.SubElement(conns, f"{{{SSD}}}Connection", startElement=a, startConnector=ac,
                      endElement=b, endConnector=bc)
    ET.SubElement(root, f"{{{SSD}}}DefaultExperiment", startTime="0", stopTime=repr(float(stop_time)))
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def make_ssp(missile_fmu, wing_fmu, out_dir, stop_time=0.3):
    """Writes out_dir/MissileWithWings/ (unzipped) and out_dir/MissileWithWings.ssp."""
    out_dir = pathlib.Path(out_dir)
    folder = out_dir / "MissileWithWings"
    shutil.rmtree(folder, ignore_errors=True)
    (folder / "resources").mkdir(parents=True)
    (folder / "SystemStructure.ssd").write_text(system_structure(stop_time))
    shutil.copy(missile_fmu, folder / "resources" / "Missile6Dof.fmu")
    shutil.copy(wing_fmu, folder / "resources" / "FoldingWing.fmu")
    archive = out_dir / "MissileWithWings.ssp"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(folder.rglob("*")):
            if f.is_file():
                z.write(f, f.relative_to(folder).as_posix())
    return folder, archive


# ---- libcosim --------------------------------------------------------------------


def run_libcosim(ssp_folder, stop_time, step):
    """libcosim's fixed-step master on the unzipped SSP; RECORDED every step."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)

    execution = CosimExecution.from_ssp_file(str(ssp_folder), step_size=int(round(step * 1e9)))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    slaves = {s.name.decode() if isinstance(s.name, bytes) else s.name: s.index for s in execution.slave_infos()}
    refs = {}
    for name, index in slaves.items():
        for v in execution.slave_variables(index):
            vname = v.name.decode() if isinstance(v.name, bytes) else v.name
            refs[(name, vname)] = v.reference
    n = int(round(stop_time / step))
    series = {key: [] for key in RECORDED}
    times = []
    for k in range(n):
        execution.step()
        times.append((k + 1) * step)
        for key in RECORDED:
            value = observer.last_real_values(slaves[key[0]], [refs[key]])[0]
            series[key].append(value)
    del execution
    return np.array(times), {k: np.array(v) for k, v in series.items()}


# ---- fmpy: the SSD read by fmpy.ssp, the FMUs by FMU2Slave ----------------------------


def run_fmpy(ssp_archive, stop_time, step):
    """fmpy's SSP support: fmpy.ssp.ssd reads the package, FMU2Slave runs
    each component, and this loop is the master, in libcosim's order (every
    component steps, then every connection is transferred), which is also
    fmpy.ssp.simulation's order, and with libcosim's communication points:
    the two then agree bit for bit.

    fmpy's own fmpy.ssp.simulate_ssp cannot run this system, and no SSD
    feature it honours changes that (fmpy 0.3.32, fmpy/ssp/simulation.py):
    it sets every connector to 0.0 (lines 179-180) and, in do_step, every
    input connector's value into its FMU before each doStep (lines
    127-129); the connections are applied only after every component has
    stepped (lines 202-204), so each wing's first doStep is preceded by
    setReal(sound_speed = 0), which FoldingWing refuses (range [1, 2000]
    m/s) and simulate_ssp raises. What could give a first value does not:
    the SSD's ParameterBindings are read (fmpy/ssp/ssd.py, _handle_element)
    but simulation.py never applies them; only the caller's parameter_set
    argument is set (set_parameters, lines 55-69, called at line 107 before
    enterInitializationMode), and line 129 overwrites it for inputs before
    the first step; SSP 1.0 connectors have no start value (ssd.py
    get_connectors keeps only name and kind; ssc:Real has only a unit in
    SystemStructureCommon.xsd) and the `input` argument (lines 193-196)
    sets only the system's own connectors, which reach the components
    through the connections after the first step. Accepting sound_speed = 0
    would weaken the wing's range check (Mach = V / a), so this loop is
    fmpy's SSP support instead (test_ssp.py checks that simulate_ssp still
    fails this way)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(ssp_archive))
    unzipped = extract(str(ssp_archive))
    components = {}
    unzip_dirs = []
    for element in ssd.system.elements:
        fmu_file = pathlib.Path(unzipped) / element.source
        md = read_model_description(str(fmu_file))
        d = extract(str(fmu_file))
        unzip_dirs.append(d)
        slave = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                          instanceName=element.name)
        slave.instantiate()
        slave.setupExperiment(startTime=0.0)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        for binding in element.parameterBindings:
            for pset in binding.parameterValues:
                for p in pset.parameters:
                    slave.setReal([vr[p.name]], [float(p.value)])
        components[element.name] = (slave, vr)
    links = [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections]

    def transfer():
        values = [components[a][0].getReal([components[a][1][ac]])[0] for a, ac, _, _ in links]
        for (a, ac, b, bc), v in zip(links, values):
            components[b][0].setReal([components[b][1][bc]], [v])

    # Initialization as libcosim does it: transfer in initialization mode
    # until the values settle. The missile's outputs do not depend on its
    # inputs, so two passes reach the fixed point (the wings see the
    # missile, then the missile sees the wings' loads).
    for slave, _ in components.values():
        slave.enterInitializationMode()
    transfer()
    transfer()
    for slave, _ in components.values():
        slave.exitInitializationMode()
    n = int(round(stop_time / step))
    series = {key: [] for key in RECORDED}
    times = []
    # libcosim's time arithmetic: communication points in whole nanoseconds,
    # converted to seconds, and each step their difference (which differs
    # from `step` in the last bits at some steps, and the missile's
    # integration with it).
    ns = int(round(step * 1e9))
    point = [k * ns / 1e9 for k in range(n + 1)]
    for k in range(n):
        for slave, _ in components.values():
            slave.doStep(currentCommunicationPoint=point[k], communicationStepSize=point[k + 1] - point[k])
        # Recorded right after the step, before the transfer, as libcosim's
        # observers see it (a wing's loads then use its inputs of the step).
        times.append((k + 1) * step)
        for key in RECORDED:
            slave, vr = components[key[0]]
            series[key].append(slave.getReal([vr[key[1]]])[0])
        transfer()
    for slave, _ in components.values():
        slave.terminate()
        slave.freeInstance()
    for d in unzip_dirs + [unzipped]:
        shutil.rmtree(d, ignore_errors=True)
    return np.array(times), {k: np.array(v) for k, v in series.items()}


# ---- fmpy container FMU ------------------------------------------------------------


def make_container(missile_fmu, wing_fmu, filename, step):
    """An fmpy container FMU of the same system: the five FMUs inside, the
    connections of the SSP, the missile's initial.alpha as a parameter and
    RECORDED as outputs (names `component.variable`)."""
    from fmpy import read_model_description
    from fmpy.container_fmu.cli import create_container_fmu
    from fmpy.container_fmu.config import Component, Configuration, Connection
    from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, ModelVariable, Unknown

    md_missile = read_model_description(str(missile_fmu))
    md_wing = read_model_description(str(wing_fmu))
    parts = {"missile": Component("missile", pathlib.Path(missile_fmu), md_missile)}
    for i in range(4):
        parts[f"wing{i}"] = Component(f"wing{i}", pathlib.Path(wing_fmu), md_wing)
    variables = {
        name: {v.name: v for v in c.modelDescription.modelVariables} for name, c in parts.items()
    }
    md = ModelDescription()
    md.fmiVersion = "2.0"
    md.modelName = "MissileWithWings"
    md.guid = "{5e2c7d8a-3f4b-4c1e-9a0b-6d7e8f901234}"
    md.instantiationToken = md.guid
    md.coSimulation = CoSimulation()
    md.coSimulation.modelIdentifier = "container_fmu"
    md.coSimulation.fixedInternalStepSize = step
    md.defaultExperiment = DefaultExperiment()
    md.defaultExperiment.startTime = "0"
    md.defaultExperiment.stopTime = "0.3"
    md.defaultExperiment.stepSize = str(step)
    # The container binary keeps value reference 0 for the time: its k-th
    # mapped variable is value reference k + 1.
    md.modelVariables.append(ModelVariable(name="time", causality="independent", type="Real",
                                           variability="continuous"))
    mappings = {}

    def expose(component, name, causality):
        inner = variables[component][name]
        v = ModelVariable(name=f"{component}.{name}", causality=causality, type="Real",
                          variability="fixed" if causality == "parameter" else "continuous")
        if causality == "parameter":
            # The SSP's binding as the container's start value (the
            # container applies it to the missile at instantiation).
            v.initial = "exact"
            v.start = repr(float(MISSILE_PARAMETERS[name]))
        else:
            v.initial = "calculated"
        md.modelVariables.append(v)
        mappings[v] = [(parts[component], inner)]

    for pname in MISSILE_PARAMETERS:
        expose("missile", pname, "parameter")
    for component, name in RECORDED:
        expose(component, name, "output")
    md.outputs = [Unknown(variable=v) for v in md.modelVariables if v.causality == "output"]
    md.initialUnknowns = list(md.outputs)
    conns = [
        Connection(parts[a], [variables[a][ac]], parts[b], [variables[b][bc]])
        for a, ac, b, bc in connections()
    ]
    config = Configuration(parallelDoStep=False, modelDescription=md, components=list(parts.values()),
                           connections=conns, variableMappings=mappings)
    with tempfile.TemporaryDirectory() as tmp:
        create_container_fmu(config, pathlib.Path(tmp), pathlib.Path(filename))
    _fix_connection_types(filename)
    return filename


def _fix_connection_types(filename):
    """fmpy 0.3.32 writes an FMI 2 connection's type as "Real", which its
    own container binary refuses ("expected one of Float32, Float64, ..."):
    rewrite container.json with "Float64"."""
    import json

    with zipfile.ZipFile(filename) as z:
        entries = {info.filename: z.read(info.filename) for info in z.infolist()}
    name = "resources/container.json"
    config = json.loads(entries[name])
    for c in config["connections"]:
        if c["variableType"] == "Real":
            c["variableType"] = "Float64"
    entries[name] = json.dumps(config, indent=4).encode()
    with zipfile.ZipFile(filename, "w", zipfile.ZIP_DEFLATED) as z:
        for entry, data in entries.items():
            z.writestr(entry, data)


def run_container(container_fmu, stop_time, step):
    from fmpy import simulate_fmu

    result = simulate_fmu(str(container_fmu), stop_time=stop_time, step_size=step, output_interval=step,
                          output=[f"{c}.{n}" for c, n in RECORDED])
    times = result["time"][1:]
    return times, {(c, n): np.asarray(result[f"{c}.{n}"][1:]) for c, n in RECORDED}


def differences(a, b):
    """Largest absolute difference of each recorded series, on a's times."""
    (ta, sa), (tb, sb) = a, b
    return {key: float(np.max(np.abs(sa[key] - np.interp(ta, tb, sb[key])))) for key in RECORDED}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--missile", default="build/Missile6Dof.fmu")
    parser.add_argument("--wing", default="build/FoldingWing.fmu")
    parser.add_argument("--out", default="build/ssp")
    parser.add_argument("--stop-time", type=float, default=0.3)
    parser.add_argument("--step", type=float, default=1e-3)
    args = parser.parse_args()
    folder, archive = make_ssp(args.missile, args.wing, args.out, args.stop_time)
    print(f"wrote {archive}")
    runs = {"libcosim": run_libcosim(folder, args.stop_time, args.step),
            "fmpy": run_fmpy(archive, args.stop_time, args.step)}
    try:
        container = make_container(args.missile, args.wing, pathlib.Path(args.out) / "MissileWithWings_container.fmu", args.step)
        runs["container"] = run_container(container, args.stop_time, args.step)
    except Exception as e:  # the container is optional in older fmpy
        import traceback
        traceback.print_exc()
        print(f"fmpy container FMU not run: {e}")
    for name, run in runs.items():
        if name != "libcosim":
            worst = differences(runs["libcosim"], run)
            print(f"libcosim vs {name}: " + ", ".join(f"{c}.{n} {d:.3g}" for (c, n), d in worst.items()))


if __name__ == "__main__":
    main()
