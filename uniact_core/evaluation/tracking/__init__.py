"""The tracker benchmark (``uniact bench trackers`` / ``uniact eval tracking``), the paper's Table 2
analog; imports the core (judge, registry, dataset, tokenizer interface), never a plugin.

"Motion tracking evaluation with discrete motion representation": trackers fed raw references
vs. references routed through the motion tokenizer first (``tok.decode(tok.encode(clip))``, the
"+FSQ" route).

* :mod:`.references` — which clean references, and what each route feeds the trackers
* :mod:`.runs` — one judged run and its metrics; running every task (workers, resume, progress)
* :mod:`.table` — :func:`~.table.tracking_table`: the tasks, the runs, the summaries
* :mod:`.report` — :func:`~.report.markdown`: the tables as markdown
* :mod:`.plot` — the ``--plot`` figure
* :mod:`.command` — the CLI command

Settings, each run with every tracker and both routes:

* ``low_quality`` — test clips of each category (text, music, trajectory) corrupted by the paper's
  noise model (``NoiseModel(scale=s)``, supplement "Robustness analysis"), for every scale of the
  sweep; scale 0 is the clean reference (reported in the sweep, not in Table 2 (a)).
* ``unseen`` — motion the tokenizer never saw, cut into ``seconds``-long pieces: the held-out
  sources of a dataset given as ``unseen_dir`` (the real corpus: ``lafan-test2`` and the OMOMO
  evaluation clip), or every MotionClip ``.npz`` under it; plus holosoma's 131.5 s dance unless
  left out (tokenizer v2 trains on it, so ``make results`` leaves it out).
* ``reconstruction`` — clean training clips of each category.

All metrics are measured against the **clean** reference (the noisy or decoded clip is only what
the tracker is fed), at the 50 Hz control rate, over the frames tracked before a fall:

* MPJPE (cm): FK of all 30 bodies, root-relative, each in its own pelvis frame
  (:func:`uniact_core.sim.metrics.metrics`, BeyondMimic's convention);
* joint velocity error (rad/s): mean |q̇ − q̇_ref| over joints and frames;
* body velocity error (cm/s): mean ‖v − v_ref‖ of the root-relative body positions above (the
  unit of the paper's "Error vel.");
* success: the motion was *performed*: no fall and MPJPE against the clean reference below
  :data:`uniact_core.sim.metrics.PERFORMED_MPJPE_CM` (8 cm); "no fall" is reported beside it.

Every (clip, noise scale) gets its own seeded noise, shared by both routes and all trackers, so
results are paired and do not depend on the number of workers.

    from uniact_core.evaluation.tracking.report import markdown
    from uniact_core.evaluation.tracking.table import tracking_table

    result = tracking_table("data/ua-net-mini-demo", ["pd", "beyondmimic"], fsq=True)
    print(markdown(result))
"""
