"""Translators from English to STL: the embedded offline translator (``autotamp.translate.offline``)
and the LLM translation loop with its syntax and semantic checks."""
