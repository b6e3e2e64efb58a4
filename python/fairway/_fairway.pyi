"""Type stubs of the Rust extension `fairway._fairway` (see `fairway`)."""

from typing import Callable, List, Optional

__all__ = [
    "OutputError",
    "RawRun",
    "RawScenario",
    "RawSweep",
    "ScenarioError",
    "capacity_json",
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
