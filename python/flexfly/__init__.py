"""flexfly: time-domain flight simulation of flexible aircraft (body-freedom flutter and
aeroelastic divergence), the same Rust library as the `flexfly` command line.

Units are the scenario's: "us" (ft, ft/s, slug/ft^3, lbf) or "si" (m, m/s, kg/m^3, N); angles
in degrees where a channel says so, eigenvalues in 1/s.

    import flexfly
    sc = flexfly.Scenario.load("scenarios/case1_x045.toml")
    st = flexfly.stability(sc)                 # flutter and divergence crossings (a dict)
    mg = flexfly.margins(sc)                   # a [control] loop's gain and phase margins (a dict)
    lq = flexfly.design(sc, {"pitch": 1.0})    # an LQR law for its surfaces: K, roots, lq["toml"]
    gl = flexfly.gust_loads(sc)                # CS-25 tuned 1-cosine gust: worst peak per channel
    tb = flexfly.turbulence(sc, monte_carlo=200)  # PSD loads, A-bar, N0; Monte Carlo RMS beside
    sw = flexfly.sweep(sc, "aircraft.wing_position", 0.3, 0.5, steps=11)  # stability per value
    m = flexfly.modes(sc, speed_ratio=0.8)     # m.eigenvalues, m.shapes, m.labels
    run = flexfly.simulate(sc)                 # run.time, run.channels["pitch"], run.units
    ident = flexfly.identify({"pitch": run.channels["pitch"]}, time=run.time)  # ERA modes
    A, B, C, D = flexfly.state_space(sc)       # control.ss(A, B, C, D)

Ctrl-C interrupts a long call (KeyboardInterrupt).
"""

from ._core import (
    FlexflyError,
    Model,
    Modes,
    Scenario,
    Simulation,
    channel_names,
    gust_loads,
    identify,
    design,
    margins,
    modes,
    simulate,
    stability,
    state_space,
    sweep,
    turbulence,
    version,
)

__all__ = [
    "FlexflyError",
    "Model",
    "Modes",
    "Scenario",
    "Simulation",
    "channel_names",
    "design",
    "gust_loads",
    "identify",
    "margins",
    "modes",
    "simulate",
    "stability",
    "state_space",
    "sweep",
    "turbulence",
    "version",
]
__version__ = version()
