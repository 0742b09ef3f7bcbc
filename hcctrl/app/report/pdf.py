"""Render a :class:`~hcctrl.app.report.document.Document` as a PDF for print.

reportlab's platypus lays out flowing text, tables and figures over pages; the DejaVu Sans
font that matplotlib ships is embedded so that the thesis's Greek symbols (ω, ζ, β) print.
A figure's PNG goes into the PDF as it is (:class:`_PngImage`): reportlab would decode every
PNG and deflate its pixels again, half the PDF's time.
"""

from __future__ import annotations

import contextlib
import struct
from dataclasses import dataclass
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
from reportlab.pdfbase import pdfdoc, pdfmetrics
from reportlab.pdfbase.ttfonts import TTFont
from reportlab.pdfgen import canvas as rl_canvas
from reportlab.platypus import Flowable, KeepTogether, PageBreak, SimpleDocTemplate, Spacer, TableStyle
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


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_PNG_COLOURS = {0: 1, 2: 3}  # PNG colour type -> samples per pixel (grey, RGB)


@dataclass(frozen=True)
class _Png:
    """A PNG's size and its compressed pixel rows (the IDAT chunks' data, joined)."""

    width: int
    height: int
    colours: int
    rows: bytes | None  # None: not a PNG the PDF takes as it is (palette, alpha, interlace)


def _read_png(path: Path) -> _Png:
    data = path.read_bytes()
    if not data.startswith(PNG_SIGNATURE):
        raise ValueError(f"{path} is not a PNG file")
    pos, idat, header = len(PNG_SIGNATURE), [], None
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat.append(chunk)
        elif kind == b"IEND":
            break
        pos += 12 + length  # length, type, data, CRC
    if header is None:
        raise ValueError(f"{path} has no PNG header")
    width, height, depth, colour_type, _, _, interlace = header
    plain = depth == 8 and colour_type in _PNG_COLOURS and interlace == 0
    return _Png(width, height, _PNG_COLOURS.get(colour_type, 0),
                b"".join(idat) if plain else None)


class _PngXObject(pdfdoc.PDFImageXObject):
    """A PDF image whose stream is a PNG's compressed rows: FlateDecode with the PNG
    predictors (PDF 32000-1:2008, 7.4.4.4, ``/Predictor 15``) gives back its pixels."""

    def __init__(self, name: str, png: _Png) -> None:
        super().__init__(name)
        self.width, self.height, self.bitsPerComponent = png.width, png.height, 8
        self.colorSpace = "DeviceRGB" if png.colours == 3 else "DeviceGray"
        self.colours = png.colours
        self.streamContent = png.rows
        self.mask = None

    def format(self, document) -> bytes:
        stream = pdfdoc.PDFStream(content=self.streamContent)
        stream.dictionary.dict.update({
            "Type": pdfdoc.PDFName("XObject"), "Subtype": pdfdoc.PDFName("Image"),
            "Width": self.width, "Height": self.height, "BitsPerComponent": 8,
            "ColorSpace": pdfdoc.PDFName(self.colorSpace),
            "Filter": pdfdoc.PDFArray([pdfdoc.PDFName("FlateDecode")]),
            "DecodeParms": pdfdoc.PDFArray([pdfdoc.PDFDictionary({
                "Predictor": 15, "Colors": self.colours, "BitsPerComponent": 8,
                "Columns": self.width})]),
            "Length": len(self.streamContent)})
        return stream.format(document)


class _PngImage(Flowable):
    """A figure's PNG drawn at ``width`` x ``height`` [pt], embedded as it is.

    It is drawn with ``canvas.drawImage(path)``, which takes the image already registered
    under its name when there is one: the PNG's own XObject (:class:`_PngXObject`) is
    registered first, where reportlab's internals are as this was written for (4.x, 5.x), and
    a PNG that PDF cannot take as it is (palette, alpha channel, interlaced) is left to
    reportlab.
    """

    def __init__(self, path: Path, png: _Png, width: float, height: float) -> None:
        super().__init__()
        self.path, self.png, self.width, self.height = str(path), png, width, height
        self.hAlign = "CENTER"  # as reportlab's Image

    def wrap(self, available_width: float, available_height: float) -> tuple[float, float]:
        return self.width, self.height

    def draw(self) -> None:
        doc = getattr(self.canv, "_doc", None)
        digest = getattr(rl_canvas, "_digester", None)
        if self.png.rows is not None and doc is not None and digest is not None:
            name = digest(f"{self.path}{None}".encode())  # drawImage's name for a file
            if doc.idToObject.get(doc.getXObjectName(name)) is None:
                image = _PngXObject(name, self.png)
                doc.addForm(name, image)
        self.canv.drawImage(self.path, 0, 0, self.width, self.height, mask=None)


def _figure(f: Figure, st: dict[str, ParagraphStyle], width: float) -> list:
    png = _read_png(Path(f.path))
    w = min(width, 170 * mm)
    h = w * png.height / png.width
    if h > 200 * mm:
        h, w = 200 * mm, 200 * mm * png.width / png.height
    return [KeepTogether([_PngImage(Path(f.path), png, w, h),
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
