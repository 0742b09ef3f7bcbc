"""The design report: one command from config to a reviewable document (HTML, PDF, JSON).

:mod:`~hcctrl.report.document` is the content model, :mod:`~hcctrl.report.html` and
:mod:`~hcctrl.report.pdf` render it, :mod:`~hcctrl.report.assemble` computes it from a config
(the composition layer: it calls :mod:`analysis` and :mod:`sim`).
"""
