"""Reading a user's SUMO configuration (``.sumocfg``): the files and clocks a run takes from it.

Only these keys are used: ``net-file``, ``route-files``, ``additional-files`` (paths relative to
the configuration's folder, as SUMO reads them), ``begin`` and ``step-length``. Every other key
is ignored, and said so: ``SumoConfig.ignored`` lists them, ``SumoConfig.warnings`` gives one
line per key for the user (the platoon's own SUMO options, ballistic update, collision handling,
seed, ..., are set by ``platoon_traci.sumo_world``).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

from platoon_traci.cycle import InputError, input_file


@dataclass(frozen=True)
class SumoConfig:
    """What a run takes from a ``.sumocfg``."""

    path: str
    network_path: str
    route_paths: tuple[str, ...]
    additional_paths: tuple[str, ...]
    begin_s: float | None
    step_length_s: float | None
    ignored: tuple[str, ...] = ()
    """The file's other keys, in its order: the run does not use them."""

    @property
    def warnings(self) -> tuple[str, ...]:
        """One line per ignored key: ``warning: <file>: <key> is ignored (<why>)``."""
        return tuple(
            f"warning: {self.path}: {key} is ignored ({IGNORED_BECAUSE.get(key, IGNORED_OTHER)})"
            for key in self.ignored
        )


USED_KEYS = ("net-file", "route-files", "additional-files", "begin", "step-length")
"""The keys a run takes from a configuration."""
IGNORED_OTHER = "the platoon sets its own SUMO options"
"""Why a key without its own reason in ``IGNORED_BECAUSE`` is ignored."""
IGNORED_BECAUSE = {
    "end": "the run lasts the drive cycle or --duration",
    "seed": "the run's --seed is SUMO's seed",
    "random": "the run's --seed is SUMO's seed",
    "step-method.ballistic": "the platoon always uses the ballistic update",
    "collision.action": "the platoon counts collisions itself (SUMO warns)",
    "time-to-teleport": "the platoon switches teleports off",
    "remote-port": "--traci attaches to a running SUMO",
    "num-clients": "--traci attaches to a running SUMO",
    "gui-settings-file": "--gui sets sumo-gui's view",
}
"""Why some ignored keys are ignored, by key."""


def _value(root: ElementTree.Element, key: str) -> str | None:
    for element in root.iter(key):
        value = element.get("value")
        if value is not None:
            return value.strip()
    return None


def _paths(root: ElementTree.Element, key: str, folder: Path) -> tuple[str, ...]:
    value = _value(root, key)
    if not value:
        return ()
    names = [n.strip() for n in value.replace(" ", ",").split(",") if n.strip()]
    return tuple(str((folder / name).resolve()) for name in names)


def _keys(root: ElementTree.Element) -> list[str]:
    """The option keys of a configuration, in order: the elements with a ``value``, directly
    under ``<configuration>`` or in its sections (``<input>``, ``<time>``, ...)."""
    keys: list[str] = []
    for child in root:
        for element in (child, *child):
            if isinstance(element.tag, str) and element.get("value") is not None:
                if element.tag not in keys:
                    keys.append(element.tag)
    return keys


def _seconds(root: ElementTree.Element, key: str, path: Path) -> float | None:
    value = _value(root, key)
    if value is None:
        return None
    try:
        seconds = float(value)
    except ValueError:
        raise InputError(f"{path}: {key} {value!r} is not a number of seconds") from None
    if not math.isfinite(seconds) or seconds < 0:
        raise InputError(f"{path}: {key} must be a finite number >= 0, got {value!r}")
    return seconds


def read_sumocfg(path: str | Path) -> SumoConfig:
    """The network, demand, additional files and clocks of a SUMO configuration."""
    cfg = input_file(path, "SUMO configuration")
    try:
        root = ElementTree.parse(cfg).getroot()
    except OSError as exc:
        raise InputError(f"SUMO configuration {cfg} cannot be read: {exc.strerror}") from None
    except (ElementTree.ParseError, UnicodeDecodeError) as exc:
        raise InputError(f"{cfg} is not a readable SUMO configuration: {exc}") from None
    folder = cfg.resolve().parent
    networks = _paths(root, "net-file", folder)
    if len(networks) != 1:
        raise InputError(f"{cfg} must name exactly one net-file, found {len(networks)}")
    step = _seconds(root, "step-length", cfg)
    if step is not None and step <= 0:
        raise InputError(f"{cfg}: step-length must be > 0")
    config = SumoConfig(
        str(cfg),
        networks[0],
        _paths(root, "route-files", folder),
        _paths(root, "additional-files", folder),
        _seconds(root, "begin", cfg),
        step,
        tuple(key for key in _keys(root) if key not in USED_KEYS),
    )
    for file in (config.network_path, *config.route_paths, *config.additional_paths):
        if not Path(file).is_file():
            raise InputError(f"{cfg} names a file that does not exist: {file}")
    return config
