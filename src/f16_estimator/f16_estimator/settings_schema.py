"""Strict models (``f16_plant.loading``) of the estimator settings: the file
(``config/estimator.yaml``, monitor angles in degrees) and the overrides a scenario's
``estimator:`` block or the estimator node's ``settings`` parameter may give. Ranges: the
physically meaningful ones (the filter is first or second order; times and thresholds positive;
the vane range ordered)."""

from __future__ import annotations

from typing import Literal

from f16_plant.loading import Strict
from pydantic import Field, model_validator


class EstimatorOverrides(Strict):
    """Settings a scenario may override (units in the names)."""

    order: Literal[1, 2] | None = None
    tau_s: float | None = Field(default=None, gt=0.0, le=60.0)
    zeta: float | None = Field(default=None, gt=0.0, le=2.0)
    cz_scale: float | None = Field(default=None, ge=0.5, le=2.0)
    bias_time_s: float | None = Field(default=None, gt=0.0, le=1000.0)
    fade_s: float | None = Field(default=None, gt=0.0, le=30.0)
    lookback_s: float | None = Field(default=None, ge=0.0, le=5.0)

    def given(self) -> dict:
        return {k: v for k, v in self.model_dump().items() if v is not None}


class MonitorFile(Strict):
    residual_threshold_deg: float = Field(gt=0.0, le=30.0)
    suspect_threshold_deg: float = Field(gt=0.0, le=30.0)
    suspect_clear_deg: float = Field(ge=0.0, le=30.0)
    persistence_s: float = Field(gt=0.0, le=10.0)
    range_min_deg: float = Field(ge=-90.0, le=90.0)
    range_max_deg: float = Field(ge=-90.0, le=180.0)
    rate_max_deg_s: float = Field(gt=0.0)
    stuck_window_s: float = Field(gt=0.0, le=10.0)
    stuck_spread_deg: float = Field(gt=0.0)
    stuck_motion_deg: float = Field(gt=0.0)
    dropout_samples: int = Field(ge=1, le=1000)

    @model_validator(mode="after")
    def _range_ordered(self):
        if not self.range_min_deg < self.range_max_deg:
            raise ValueError(f"range_min_deg ({self.range_min_deg}) must be below range_max_deg "
                             f"({self.range_max_deg})")
        if not self.suspect_clear_deg <= self.suspect_threshold_deg <= self.residual_threshold_deg:
            raise ValueError(f"need suspect_clear_deg ({self.suspect_clear_deg}) <= suspect_threshold_deg "
                             f"({self.suspect_threshold_deg}) <= residual_threshold_deg "
                             f"({self.residual_threshold_deg})")
        return self


class EstimatorFile(EstimatorOverrides):
    """``estimator.yaml``: schema_version 1, every filter setting, the monitor block."""

    schema_version: Literal[1]
    order: Literal[1, 2]
    tau_s: float = Field(gt=0.0, le=60.0)
    zeta: float = Field(gt=0.0, le=2.0)
    cz_scale: float = Field(ge=0.5, le=2.0)
    bias_time_s: float = Field(gt=0.0, le=1000.0)
    fade_s: float = Field(gt=0.0, le=30.0)
    lookback_s: float = Field(ge=0.0, le=5.0)
    rate_filter_s: float = Field(gt=0.0, le=1.0)
    monitor: MonitorFile
