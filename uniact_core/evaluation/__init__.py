"""Evaluation: HumanML3D-protocol metrics (:mod:`.metrics`) and the TMR-style feature extractor
(:mod:`.evaluator`). See ``docs/EVALUATION.md``."""

from uniact_core.evaluation import metrics
from uniact_core.evaluation.evaluator import Evaluator, EvaluatorConfig, train_evaluator

__all__ = ["Evaluator", "EvaluatorConfig", "metrics", "train_evaluator"]
