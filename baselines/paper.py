"""The paper's published results (Yan et al. 2024, Section 3; MODEL.md section 11), the
numbers every reproduction compares with."""

DIRECT_TABLES = {
    44.0: {"constant": {12: 144.91, 15: 135.87, 18: 128.24, 21: None, 25: None},
           "signed": {12: 144.68, 15: 135.90, 18: 127.03, 21: 120.96, 25: 116.65, 30: None}},
    65.0: {"constant": {12: 230.86, 15: None, 18: None, 21: None},
           "signed": {12: 174.24, 15: 158.29, 18: 150.61, 21: 153.68}},
}
"""Tables 3 and 4 (and Fig. 7's tumble at chi = 30 deg): deorbit days of strategies 1
('constant') and 2 ('signed') by libration limit chi [deg], the osculating a down to
R_E + 450 km; None = unstable."""

STRATEGY_3_DAYS = {44.0: 125.92, 65.0: 172.74}
"""Strategy 3's deorbit days."""

STRATEGY_NAMES = {"constant": "strategy 1", "signed": "strategy 2"}
