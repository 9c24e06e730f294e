import pytest

from cocarry.control import STANDARD_GRAVITY, MassEstimator
from cocarry.errors import CocarryError


def test_mass_from_vertical_force():
    est = MassEstimator()
    for f in (97.0, 99.0, 98.0, float("nan")):
        est.add(f)
    assert est.samples == 3
    assert est.estimate() == pytest.approx(98.0 / STANDARD_GRAVITY)


def test_no_sample_or_no_load_is_an_error():
    with pytest.raises(CocarryError, match="no valid"):
        MassEstimator().estimate()
    est = MassEstimator()
    est.add(-3.0)
    with pytest.raises(CocarryError, match="held"):
        est.estimate()
