"""Registry-wide: every fault kind names an estimator family that exists (or none: its scale is
kept), and every family is named by some kind (none is dead)."""

from __future__ import annotations

from sra_aug.library.faults import catalogue
from sra_aug.scale.estimate import ESTIMATORS


def test_every_kind_names_a_known_estimator_family():
    unknown = [(k.fault_class, k.domain, k.kind, k.estimator) for k in catalogue.kinds()
               if k.estimator and k.estimator not in ESTIMATORS]
    assert unknown == []


def test_every_family_is_used_and_the_scale_of_unused_kinds_is_kept():
    used = {k.estimator for k in catalogue.kinds()}
    assert set(ESTIMATORS) <= used
    kept = {k.kind for k in catalogue.kinds() if not k.estimator}
    # the kinds whose scale is unused by nature (docs/scale.md)
    assert {"breakage", "open", "clogging", "stuck", "stuck_at", "stuck_open", "stuck_closed"} <= kept
    assert not kept & {"sticking", "leakage", "backlash", "offset", "delay", "fouling"}


def test_one_pin_kinds_name_the_reference_their_element_has():
    from sra_aug.library import registry

    for k in catalogue.kinds(fault_class="connector", pins=1):
        if k.reference:
            assert k.reference in {p.name for p in registry()[k.element].parameters}, k.kind
