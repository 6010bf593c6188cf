"""The plant with the Qbmove VSA as its joint, co-simulated through the two FMUs.

`AerialArmPlant` runs with `external_joint = true`; `QbmoveVSA` reads the plant's link angle
and attitude (and rates) and returns the shaft's torque and stiffness. At each communication
point t the plant's state goes to the device, the device's torque and stiffness at that state
go to the plant, and both step to t + h: the device with the shaft extrapolated along its
rate, the plant with the torque extrapolated through the stiffness (see docs/qbmove.md), so
the spring coupling loses no energy to the step.

`bench()` is the identification's set-up: the PVTOL clamped (its mass and inertia made so
large that it does not move: 1e9 kg and kg.m2, a relative 1e-11 on the link's inertia) and
gravity off, the arm swinging freely from a deflection as in the report's free swing.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import fmu_dir
from .fmu import Fmu

QBMOVE_FILE = "QbmoveVSA.fmu"

#: The plant's state the device reads, plant name = device name.
SHAFT = ("theta12", "theta1", "theta12_dot", "theta1_dot")
#: What a run records of each unit.
PLANT_SIGNALS = ("theta12", "theta1", "theta12_dot", "theta1_dot", "x1", "z1")
QBMOVE_SIGNALS = ("tau_joint", "joint_stiffness", "deflection", "motor_1", "motor_2",
                  "motor_1_meas", "motor_2_meas", "shaft_meas")

#: The clamped PVTOL of the bench.
CLAMPED = {"m1": 1e9, "J1": 1e9}


def qbmove_fmu() -> Path:
    return fmu_dir() / QBMOVE_FILE


def plant_fmu() -> Path:
    return fmu_dir() / "AerialArmPlant.fmu"


@dataclass
class Run:
    """Signals of a coupled run, one sample per communication point (t = 0 included)."""

    time: np.ndarray
    signals: dict[str, np.ndarray] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.signals[name]


def bench(theta0: float, stiffness: float = 8.0, stop_time: float = 2.0, h: float = 1e-3, *,
          plant: dict | None = None, qbmove: dict | None = None,
          plant_path: Path | None = None, qbmove_path: Path | None = None) -> Run:
    """The free swing of the arm on the Qbmove from θ12 = `theta0` (the device's equilibrium
    at 0, its stiffness at `stiffness`), base clamped, no gravity, no control action."""
    plant_values = {"external_joint": True, "g": 0.0, "limits_enabled": False,
                    "theta12_0": float(theta0), **CLAMPED, **(plant or {})}
    qb_values = {"command_mode": 2, "theta_eq": 0.0, "stiffness_ref": float(stiffness),
                 **(qbmove or {})}
    return couple(plant_values, qb_values, stop_time, h, plant_path=plant_path,
                  qbmove_path=qbmove_path)


def couple(plant_values: dict, qbmove_values: dict, stop_time: float, h: float, *,
           plant_path: Path | None = None, qbmove_path: Path | None = None) -> Run:
    """Plant + Qbmove with their commands held at the start values (no controller)."""
    n = int(round(stop_time / h))
    plant = Fmu(plant_path or plant_fmu(), plant_values, stop_time=stop_time,
                instance_name="plant")
    try:
        qb = Fmu(qbmove_path or qbmove_fmu(), qbmove_values, stop_time=stop_time,
                 instance_name="qbmove", initialize=False)
        try:
            qb.set(**dict(zip(SHAFT, plant.reals(SHAFT))))
            qb.exit_initialization()
            rows_p, rows_q = [], []
            for k in range(n + 1):
                shaft = plant.reals(SHAFT)
                qb.set(**dict(zip(SHAFT, shaft)))
                tau, sigma = qb.reals(("tau_joint", "joint_stiffness"))
                plant.set(tau_joint=tau, joint_stiffness=sigma)
                rows_p.append(plant.reals(PLANT_SIGNALS))
                rows_q.append(qb.reals(QBMOVE_SIGNALS))
                if k < n:
                    qb.step(h)
                    plant.step(h)
        finally:
            qb.free()
    finally:
        plant.free()
    time = np.arange(n + 1) * h
    signals = dict(zip(PLANT_SIGNALS, np.array(rows_p).T))
    signals.update(zip(QBMOVE_SIGNALS, np.array(rows_q).T))
    return Run(time, signals)


def link_inertia(plant: dict | None = None) -> float:
    """The link's inertia about the joint, J2 + m2 |d2|², from the plant's defaults (Table
    I) or `plant`'s overrides: the inertia a clamped-base swing identifies against."""
    p = {"J2": 0.3 * 0.4 * 0.4 / 12.0, "m2": 0.3, "d2x": 0.0, "d2z": 0.2, **(plant or {})}
    return p["J2"] + p["m2"] * (p["d2x"] ** 2 + p["d2z"] ** 2)
