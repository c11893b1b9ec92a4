import matplotlib
import pytest
from hypothesis import HealthCheck, settings

matplotlib.use("Agg")

# CI shares a 2-core machine: no per-example deadline (tests never assert on
# time), and a fixed derandomized profile so a run is reproducible.
settings.register_profile(
    "drivetrain",
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("drivetrain")


@pytest.fixture
def mplcleanup():
    """Close every figure a test opened."""
    import matplotlib.pyplot as plt

    yield
    plt.close("all")


def pytest_addoption(parser):
    """Options of the fuzz suite (tests/fuzz)."""
    group = parser.getgroup("fuzz", "input-file fuzzing (tests/fuzz)")
    group.addoption("--fuzz-all", action="store_true",
                    help="Run the full fuzz campaign (thousands of cases) instead "
                    "of the CI sample.")
    group.addoption("--fuzz-cases", type=int, default=None,
                    help="Number of fuzz cases to run (overrides the default sample).")
    group.addoption("--fuzz-seed", type=int, default=None,
                    help="Seed of the fuzz campaign (default: the CI seed).")
