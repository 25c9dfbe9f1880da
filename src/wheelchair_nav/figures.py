"""Summaries and formatting of measured figures, where a missing figure is None."""
import statistics


def fmt(value, digits=2):
    return "n/a" if value is None else f"{value:.{digits}f}"


def median(values):
    """The median of the values that are not None; None for none."""
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def percentile(values, q):
    """Nearest-rank q-quantile (as common/percentile.hpp): a measured value; None for none."""
    if not values:
        return None
    ordered = sorted(values)
    rank = max(1, min(len(ordered), int(-(-q * len(ordered) // 1))))
    return ordered[rank - 1]
