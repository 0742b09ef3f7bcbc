"""Render a :class:`~hcctrl.app.report.document.Document` as a PDF for print.

reportlab's platypus lays out flowing text, tables and figures over pages; the DejaVu Sans
font that matplotlib ships is embedded so that the thesis's Greek symbols (ω, ζ, β) print.
"""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Iterator
from xml.sax.saxutils import escape

import matplotlib
import numpy as np
from reportlab import rl_config
from reportlab.lib import colors
from reportlab.lib.pagesizes import A4
from reportlab.lib.styles import ParagraphStyle, getSampleStyleSheet
from reportlab.lib.units import mm
from reportlab.lib.utils import ImageReader
from reportlab.pdfbase import pdfmetrics
from reportlab.pdfbase.ttfonts import TTFont
from reportlab.platypus import Image, KeepTogether, PageBreak, SimpleDocTemplate, Spacer, TableStyle
from reportlab.platypus import Paragraph as RLParagraph
from reportlab.platypus import Table as RLTable

from hcctrl.app.report.document import (
    APPENDIX_LETTERS,
    NEGATIVE_VERDICTS,
    POSITIVE_VERDICTS,
    BulletList,
    Document,
    Figure,
    Paragraph,
    Section,
    Table,
    Verdict,
)

_FONT = "DejaVuSans"
_FONT_BOLD = "DejaVuSans-Bold"
_CELL_PT = 8.0  # table cell font size [pt]


def _register_fonts() -> None:
    if _FONT in pdfmetrics.getRegisteredFontNames():
        return
    ttf = Path(matplotlib.get_data_path()) / "fonts" / "ttf"
    pdfmetrics.registerFont(TTFont(_FONT, str(ttf / "DejaVuSans.ttf")))
    pdfmetrics.registerFont(TTFont(_FONT_BOLD, str(ttf / "DejaVuSans-Bold.ttf")))
    pdfmetrics.registerFontFamily(_FONT, normal=_FONT, bold=_FONT_BOLD, italic=_FONT,
                                  boldItalic=_FONT_BOLD)


def _styles() -> dict[str, ParagraphStyle]:
    base = getSampleStyleSheet()
    body = ParagraphStyle("body", parent=base["BodyText"], fontName=_FONT, fontSize=9.5,
                          leading=12.5)
    return {
        "title": ParagraphStyle("title", parent=base["Title"], fontName=_FONT_BOLD),
        "subtitle": ParagraphStyle("subtitle", parent=body, textColor=colors.grey),
        "h2": ParagraphStyle("h2", parent=base["Heading2"], fontName=_FONT_BOLD,
                             textColor=colors.HexColor("#25507a")),
        "body": body,
        "cell": ParagraphStyle("cell", parent=body, fontSize=_CELL_PT, leading=10),
        "cellhead": ParagraphStyle("cellhead", parent=body, fontSize=_CELL_PT, leading=10,
                                   fontName=_FONT_BOLD),
        "caption": ParagraphStyle("caption", parent=body, fontSize=8.5,
                                  textColor=colors.HexColor("#444444")),
        "bullet": ParagraphStyle("bullet", parent=body, fontSize=9, leading=11.5, leftIndent=10,
                                 bulletIndent=2),
        "pass": ParagraphStyle("pass", parent=body, fontName=_FONT_BOLD, fontSize=11.5,
                               leading=15, backColor=colors.HexColor("#e3f4e1"),
                               borderPadding=5, spaceBefore=4, spaceAfter=7),
        "fail": ParagraphStyle("fail", parent=body, fontName=_FONT_BOLD, fontSize=11.5,
                               leading=15, backColor=colors.HexColor("#fbe3e1"),
                               borderPadding=5, spaceBefore=4, spaceAfter=7),
    }


def _column_widths(t: Table, width: float) -> list[float]:
    """Column widths: each column at least fits its longest word (measured in the cell fonts,
    plus the cell padding); the rest of the width goes to the columns with long text, in
    proportion to their typical length."""
    char_pt = 4.9  # average glyph width of the 8 pt cell font [pt]
    padding_pt = 12.0 + 1.0  # reportlab's default 6 pt left and right, and a margin
    minimum, extra = [], []
    for i, head in enumerate(t.header):
        texts = [str(row[i]) for row in t.rows] + [head]
        widest = max([pdfmetrics.stringWidth(w, _FONT, _CELL_PT)
                      for text in texts[:-1] for w in text.split()]
                     + [pdfmetrics.stringWidth(w, _FONT_BOLD, _CELL_PT) for w in head.split()]
                     + [0.0])
        typical = float(np.percentile([len(x) for x in texts], 90))
        minimum.append(min(widest, 24 * char_pt) + padding_pt)
        extra.append(max(min(typical, 70.0) * char_pt - minimum[-1], 0.0))
    spare = width - sum(minimum)
    if spare <= 0:
        return [width * m / sum(minimum) for m in minimum]
    total = sum(extra) or 1.0
    return [m + spare * e / total for m, e in zip(minimum, extra)]


def _table(t: Table, st: dict[str, ParagraphStyle], width: float) -> list:
    data = [[RLParagraph(escape(h), st["cellhead"]) for h in t.header]]
    data += [[RLParagraph(escape(c), st["cell"]) for c in row] for row in t.rows]
    table = RLTable(data, repeatRows=1, colWidths=_column_widths(t, width))
    style = [("GRID", (0, 0), (-1, -1), 0.4, colors.HexColor("#bbbbbb")),
             ("BACKGROUND", (0, 0), (-1, 0), colors.HexColor("#e8eef5")),
             ("VALIGN", (0, 0), (-1, -1), "TOP")]
    if t.verdict_column is not None:
        for r, row in enumerate(t.rows, 1):
            word = row[t.verdict_column].strip().split(" ")[0].lower()
            if word in POSITIVE_VERDICTS:
                style.append(("BACKGROUND", (t.verdict_column, r), (t.verdict_column, r),
                              colors.HexColor("#e3f4e1")))
            elif word in NEGATIVE_VERDICTS:
                style.append(("BACKGROUND", (t.verdict_column, r), (t.verdict_column, r),
                              colors.HexColor("#fbe3e1")))
    table.setStyle(TableStyle(style))
    out = [table, Spacer(1, 4 * mm)]
    if t.caption:
        out.insert(0, RLParagraph(f"<b>{escape(t.caption)}</b>", st["body"]))
    return out


def _figure(f: Figure, st: dict[str, ParagraphStyle], width: float) -> list:
    w_px, h_px = ImageReader(str(f.path)).getSize()
    w = min(width, 170 * mm)
    h = w * h_px / w_px
    if h > 200 * mm:
        h, w = 200 * mm, 200 * mm * w_px / h_px
    return [KeepTogether([Image(str(f.path), width=w, height=h),
                          RLParagraph(escape(f.caption), st["caption"])]), Spacer(1, 4 * mm)]


def _section(section: Section, heading: str, st: dict[str, ParagraphStyle],
             width: float) -> list:
    story: list = [RLParagraph(escape(heading), st["h2"])]
    for block in section.blocks:
        if isinstance(block, Paragraph):
            story.append(RLParagraph(escape(block.text), st["body"]))
            story.append(Spacer(1, 2 * mm))
        elif isinstance(block, Verdict):
            story.append(RLParagraph(escape(block.text), st["pass" if block.passed else "fail"]))
        elif isinstance(block, BulletList):
            story += [RLParagraph(escape(item), st["bullet"], bulletText="•")
                      for item in block.items]
            story.append(Spacer(1, 2 * mm))
        elif isinstance(block, Table):
            story += _table(block, st, width)
        else:
            story += _figure(block, st, width)
    return story


def write_pdf(doc: Document, path: Path) -> None:
    """Write the report as a PDF at ``path``: the summary on the first page, then one page
    break before each numbered section and each appendix."""
    _register_fonts()
    st = _styles()
    template = SimpleDocTemplate(str(path), pagesize=A4, leftMargin=18 * mm, rightMargin=18 * mm,
                                 topMargin=16 * mm, bottomMargin=16 * mm, title=doc.title)
    width = template.width
    story: list = [RLParagraph(escape(doc.title), st["title"]),
                   RLParagraph(escape(doc.subtitle), st["subtitle"]), Spacer(1, 6 * mm)]
    parts = [(f"{i}. {s.title}", s) for i, s in enumerate(doc.sections, 1)]
    parts += [(f"Appendix {c}. {s.title}", s) for c, s in zip(APPENDIX_LETTERS, doc.appendices)]
    if doc.summary is not None:
        parts.insert(0, (doc.summary.title, doc.summary))
    for i, (heading, section) in enumerate(parts):
        if i > 0:
            story.append(PageBreak())
        story += _section(section, heading, st, width)

    def _footer(canvas, document) -> None:
        canvas.saveState()
        canvas.setFont(_FONT, 7.5)
        canvas.drawRightString(A4[0] - 18 * mm, 9 * mm, f"{doc.title} — page {document.page}")
        canvas.restoreState()

    with _binary_streams():
        template.build(story, onFirstPage=_footer, onLaterPages=_footer)


@contextlib.contextmanager
def _binary_streams() -> Iterator[None]:
    """reportlab writes the page and image streams deflated, without its default ASCII85
    layer on top: the figures are most of the file, and its pure-Python ASCII85 encoder
    took most of the PDF's time (and a quarter more bytes)."""
    previous = rl_config.useA85
    rl_config.useA85 = 0
    try:
        yield
    finally:
        rl_config.useA85 = previous
