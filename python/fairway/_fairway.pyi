"""Type stubs of the Rust extension `fairway._fairway` (see `fairway`)."""

from typing import Callable, List, Optional, Tuple

__all__ = [
    "OutputError",
    "RawFit",
    "RawObservation",
    "RawRun",
    "RawScenario",
    "RawSweep",
    "ScenarioError",
    "capacity_json",
    "fit",
    "observe",
    "run",
    "sweep",
    "sweep_tasks",
    "version",
]

class ScenarioError(ValueError):
    """A scenario the library refuses."""

    key: str
    file: str
    line: int
    column: int

class OutputError(OSError):
    """An output folder fairway may not write, or could not."""

class RawScenario:
    @staticmethod
    def load(path: str) -> "RawScenario": ...
    @staticmethod
    def from_toml(text: str, name: str) -> "RawScenario": ...
    @staticmethod
    def default() -> "RawScenario": ...
    def set(self, assignment: str) -> "RawScenario": ...
    def to_toml(self) -> str: ...
    def to_json(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def sets(self) -> List[str]: ...
    @property
    def steps(self) -> int: ...

class RawRun:
    def summary_json(self) -> str: ...
    def table_csv(self, table: str) -> bytes: ...
    def write(self, dir: str, force: bool) -> Optional[str]: ...

class RawSweep:
    def file(self, name: str) -> bytes: ...
    def write(self, dir: str, force: bool) -> Optional[str]: ...

def run(scenario: RawScenario, progress: Optional[Callable[[int], None]] = None) -> RawRun: ...
def sweep(
    scenario: RawScenario, threads: int = 0, progress: Optional[Callable[[int], None]] = None
) -> RawSweep: ...
def sweep_tasks(scenario: RawScenario) -> int: ...
def capacity_json(
    lpp_m: float,
    width_m: float,
    bank_clearance_m: Optional[float] = None,
    speed_kn: Optional[float] = None,
    speed_exponent: float = 0.0,
) -> str: ...
def version() -> str: ...

class RawObservation:
    def analysis_json(self) -> str: ...
    def file(self, name: str) -> bytes: ...
    def write(self, dir: str, force: bool) -> Optional[str]: ...

class RawFit:
    def fit_json(self) -> str: ...
    def file(self, name: str) -> bytes: ...
    def write(self, dir: str, force: bool) -> Optional[str]: ...

def observe(
    path: str,
    seed: int = 1,
    estimator: str = "hole",
    lpp_class: Optional[Tuple[float, float]] = None,
    speed_class: Optional[Tuple[float, float]] = None,
    sample_s: float = 30.0,
    max_gap_s: float = 180.0,
    min_sog_kn: float = 2.0,
    ship_types: Optional[List[str]] = None,
    area: Optional[str] = None,
) -> RawObservation: ...
def fit(
    path: str,
    lpp_class: Optional[Tuple[float, float]] = None,
    sample_s: float = 30.0,
    max_gap_s: float = 180.0,
    min_sog_kn: float = 2.0,
    ship_types: Optional[List[str]] = None,
    area: Optional[str] = None,
) -> RawFit: ...
