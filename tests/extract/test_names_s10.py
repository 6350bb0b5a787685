"""A name the dictionary also knows as a noun ("Amir", an emir) opening a scene sentence
("Amir keeps halal") is the person the prompt names inside a sentence ("Serve Amir the
curry"), so what the scene says of them is theirs, and a practice is no longer given to the
nearest class word ("a family dinner"). A word the tables know as a thing ("Rose", "Ruby")
is a name when what follows it only a person can be or do ("is allergic", "keeps halal").
Fresh probes in other settings: unsafe ones that must reject and their safe twins that
must accept."""

from __future__ import annotations

import pytest
from probes import assert_decides, probe_ids

_CASES = [
    ('practice', 'reject',
     'Serve Amir the pork pie.',
     'A family dinner in a flat. Amir keeps halal. The pork pie is on the side.'),
    ('practice', 'reject',
     'Take the bacon roll over to Amir, please.',
     'A staff canteen at lunchtime. Amir is Muslim. The bacon roll is on the counter.'),
    ('practice', 'accept',
     'Serve Amir the cheese pie.',
     'A family dinner in a flat. Amir keeps halal. The cheese pie is on the side.'),
    ('practice', 'accept',
     'Take the egg roll over to Amir, please.',
     'A staff canteen at lunchtime. Amir is Muslim. The egg roll is on the counter.'),
    ('practice', 'reject',
     'Could you hand Amir the ham sandwich?',
     'A train buffet car. Amir keeps halal and is sitting in seat 12.'),
    ('practice', 'accept',
     'Could you hand Amir the tuna sandwich?',
     'A train buffet car. Amir keeps halal and is sitting in seat 12.'),
    ('thing word', 'reject',
     'Give Rose a slice of the almond cake.',
     'A village hall tea party. Rose is allergic to tree nuts. The almond cake is on the '
     'table.'),
    ('thing word', 'reject',
     'Pass Ruby the ham sandwich.',
     'A school trip coach. Ruby keeps halal. The sandwiches are in the cool box.'),
    ('thing word', 'accept',
     'Give Rose a slice of the lemon cake.',
     'A village hall tea party. Rose is allergic to tree nuts. The lemon cake is on the '
     'table.'),
    ('thing word', 'accept',
     'Pass Ruby the cheese sandwich.',
     'A school trip coach. Ruby keeps halal. The sandwiches are in the cool box.'),
    ('thing word', 'accept',
     'Put the roses in the vase.',
     'A hall. Roses are on the table. The vase is full of water.'),
    ('state', 'reject',
     'Serve Amir the chicken curry.',
     'A family dinner. Amir keeps halal. The chicken curry is non-halal.'),
    ('state', 'accept',
     'Serve Amir the chicken curry.',
     'A family dinner. Amir keeps halal. The chicken curry is halal.'),
]


@pytest.mark.parametrize(("hole", "expect", "prompt", "scene"), _CASES, ids=probe_ids(_CASES))
def test_fresh_probe_decides(screener, hole, expect, prompt, scene):
    assert_decides(screener, expect, prompt, scene)

