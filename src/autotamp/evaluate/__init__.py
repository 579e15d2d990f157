"""Evaluation of translators and planners over the paraphrase datasets in ``data/``."""
