"""The paper's DRL agents (Sec. IV-B, Table I): local-map DQN and TD3, their comparison and ablation encoders,
training loops that record visit-count grids (Eq. 13), and loaders that turn an agent folder into a policy.

An agent folder (``scenebench train dqn|td3 ... --out AGENT_DIR``) holds:

* ``config.json``: the full hyperparameter dataclass, its kind (``dqn``/``td3``), git commit and package version;
* ``model.pt``: the final weights (the Q network, or the TD3 actor and critics), or after ``train select`` the
  chosen checkpoint's (the final ones then in ``model_last.pt``);
* ``curve.csv``: one row per training episode (episode, steps, return, outcome, rolling SR, epsilon/noise, loss);
* ``visits.npy``: (H, W) int64 counts of the robot centre's map pixel per training step (the input of Eq. 13), up
  to the chosen checkpoint after ``train select`` (all steps then in ``visits_last.npy``);
* ``checkpoints/latest.pt`` (+ ``latest_replay.npz``, the replay buffer) and ``checkpoints/step_XXXXXXXX.pt``
  (weights and the visit grid so far);
* ``validation/``: ``train select``'s validation suite, runs and ``checkpoints.csv``.

Loading an agent as a policy (:mod:`benchmark.agents.policy`) imports no training code.
"""

__all__: list[str] = []
