"""``toursplit``: giant tours, an exact split into sorties over the rendezvous RNPs, a late-acceptance local search.

See ``docs/toursplit.md`` for the design and its justification.
"""

from .moves import DEFAULT_ODDS, MoveOdds
from .solve import default_stop, solve

__all__ = ["solve", "default_stop", "MoveOdds", "DEFAULT_ODDS"]
