"""The run's reporters: the hall of fame against the rule it implements."""

import random

from neatcomp.reporters import HallOfFame


def _reference_top(offers, size):
    """The hall of fame's rule written plainly: each key keeps its first offer of its
    highest fitness, but an offer that finds the hall full and ranks at or below its lowest
    entry is dropped; the rank is (fitness, earlier generation, smaller key)."""
    entries = {}
    for key, fitness, generation in offers:
        old = entries.get(key)
        if old is not None and old[0] >= fitness:
            continue
        if old is None and len(entries) >= size:
            worst = min(entries, key=lambda k: (entries[k][0], -entries[k][1], -k))
            if (fitness, -generation, -key) <= (entries[worst][0], -entries[worst][1], -worst):
                continue
            del entries[worst]
        entries[key] = (fitness, generation)
    return sorted(((k, f, g) for k, (f, g) in entries.items()),
                  key=lambda e: (e[1], -e[2], -e[0]), reverse=True)


def test_the_hall_of_fame_keeps_the_highest_ranked_genomes_as_its_rule_says():
    rng = random.Random(3)
    for trial in range(200):
        hall, offers = HallOfFame(size=rng.choice([1, 3, 10])), []
        for generation in range(rng.randint(1, 12)):
            for _ in range(rng.randint(1, 40)):
                # few distinct fitness values and reused keys: ties and re-offers abound
                offers.append((rng.randrange(60), float(rng.randrange(-8, 8)), generation))
        for key, fitness, generation in offers:
            hall.offer(key, fitness, generation, genome={"key": key})
        got = [(k, f, g) for k, f, g, _ in hall.ranked()]
        assert got == _reference_top(offers, hall.size), trial
        assert all(genome == {"key": k} for k, _, _, genome in hall.ranked())
