"""The papers' own figures through Python (seed 001: Cardoso et al., SainSmart S5), typed in from
the text: Example 1 and Table 3's tool points, eq. (63)'s gravity vector, Table 8's m_lim."""

import math

import numpy as np
import pytest

DEG = math.pi / 180


def table2_pose(t1, t2, t3):
    """Table 2's angles (θ3 from the straightened arm) in robots/sainsmart_s5.json's Table 1
    convention, θ3 + 90°."""
    return [t1 * DEG, t2 * DEG, (t3 + 90) * DEG, 0.0]


def printed(value, decimals):
    """The value as the paper prints it."""
    return round(value, decimals) + 0.0


def test_example_1_tool_point(sainsmart):
    x, y, z = 100 * sainsmart.fk(table2_pose(30, 45, 60))[:3, 3]
    assert (printed(x, 4), printed(y, 4), printed(z, 4)) == (2.6195, 1.5123, 23.8454)


TABLE_3 = [  # θ1, θ2, θ3 (deg) -> x, y, z (cm)
    (45, 0, 0, 19.4454, 19.4454, 0.0000), (30, 0, 0, 23.8157, 13.7500, 0.0000),
    (60, 0, 0, 13.7500, 23.8157, 0.0000), (45, 30, 0, 16.8402, 16.8402, 13.7500),
    (45, 45, 0, 13.7500, 13.7500, 19.4454), (45, 60, 0, 9.7227, 9.7227, 23.8157),
    (30, 30, 0, 20.6250, 11.9078, 13.7500), (60, 45, 0, 9.7227, 16.8402, 19.4454),
]


def test_table_3_tool_points_in_one_batch(sainsmart):
    poses = np.array([table2_pose(*row[:3]) for row in TABLE_3])
    points = 100 * sainsmart.fk(poses)[:, :3, 3]
    for row, p in zip(TABLE_3, points):
        assert [printed(v, 4) for v in p] == pytest.approx(list(row[3:]), abs=1e-9), row


def test_equation_63_gravity(sainsmart):
    # Table 1 and Table 7, typed in.
    a2, g = 0.105, 9.81
    m2, m3, m4 = 0.0533, 0.15858, 0.1298
    l2, l3, l4 = 0.0515, 0.0199, 0.0956
    q = np.random.default_rng(63).uniform(-3, 3, size=(30, 4))
    c2, s23 = np.cos(q[:, 1]), np.sin(q[:, 1] + q[:, 2])
    expected = np.zeros((30, 4))
    expected[:, 1] = g * m4 * (l4 * s23 + a2 * c2) + g * m3 * (l3 * s23 + a2 * c2) + g * l2 * m2 * c2
    expected[:, 2] = g * s23 * (l4 * m4 + l3 * m3)
    assert np.max(np.abs(sainsmart.gravity(q) - expected)) < 1e-14
    # The arm at rest: the whole torque is gravity's.
    assert np.max(np.abs(sainsmart.rnea(q, 0 * q, 0 * q) - expected)) < 1e-14


@pytest.mark.parametrize("task,m_lim", [("robots/tasks/cardoso_table8_link2.json", 0.5798),
                                        ("robots/tasks/cardoso_table8_link3.json", 0.6298)])
def test_table_8_m_lim_by_listing_1(armcap, task, m_lim):
    result = armcap.payload("robots/sainsmart_s5.json", task, method="paper")
    assert result["m_lim_kg"] == m_lim
    # The payload is m_lim less link 4's 129.8 g (Table 7).
    assert result["payload_kg"] == pytest.approx(m_lim - 0.1298, abs=1e-12)
