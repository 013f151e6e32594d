"""Evaluation: metrics, the TMR-style evaluator, the paper's three tables (generation, tracking, latency).
Imports the core (generator, judge, registry, dataset), never a plugin. See ``docs/EVALUATION.md``.

Names resolve lazily so that the CLI, which imports the command modules, does not pay for torch.
"""

from importlib import import_module

__all__ = ["Evaluator", "EvaluatorConfig", "metrics", "train_evaluator"]


def __getattr__(name: str):
    if name == "metrics":
        return import_module("uniact_core.evaluation.metrics")
    if name in ("Evaluator", "EvaluatorConfig", "train_evaluator"):
        return getattr(import_module("uniact_core.evaluation.evaluator"), name)
    raise AttributeError(name)
