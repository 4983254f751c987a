"""The paper's deep-reinforcement-learning planner, as a plugin (torch is imported only here).

- :mod:`~coroute_solvers.drl.batch` -- instances as tensors (any family; the paper family drawn in torch);
- :mod:`~coroute_solvers.drl.env` -- the batched environment, docs/model.md's rules, and its feasibility mask;
- :mod:`~coroute_solvers.drl.model` -- the attention encoder-decoder policy;
- :mod:`~coroute_solvers.drl.rollout` -- running a policy, decoding its actions into a plan;
- :mod:`~coroute_solvers.drl.train` -- REINFORCE with a greedy-rollout baseline, ``coroute train``;
- :mod:`~coroute_solvers.drl.checkpoint` -- training and inference checkpoints, the shipped ones;
- :mod:`~coroute_solvers.drl.augment` -- symmetries of the map and multiple starts, for ``drl-aug``;
- :mod:`~coroute_solvers.drl.solve` -- the ``drl-greedy``, ``drl-sample`` and ``drl-aug`` solvers.
"""

from .solve import solve_aug, solve_greedy, solve_sample

__all__ = ["solve_aug", "solve_greedy", "solve_sample"]
