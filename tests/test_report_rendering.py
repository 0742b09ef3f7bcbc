"""Report rendering and output handling: self-contained HTML, PDF, atomic replacement."""

from __future__ import annotations

import base64
import io
import re
import zlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from hcctrl.app.report.document import Document, Figure, Paragraph, Section, Table  # noqa: E402
from hcctrl.app.report.html import render_html  # noqa: E402
from hcctrl.app.report.output import MARKER, staged_folder  # noqa: E402
from hcctrl.app.report.pdf import write_pdf  # noqa: E402
from hcctrl.app.report.progress import Progress  # noqa: E402
from hcctrl.errors import ConfigError  # noqa: E402


@pytest.fixture()
def doc(tmp_path):
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    png = tmp_path / "line.png"
    fig.savefig(png)
    plt.close(fig)
    return Document("Title ω_h", "sub", [
        Section("One", [Paragraph("ζ_h = 0.1 <b>not markup</b> & more"),
                        Table(["quantity", "verdict"], [["a", "agrees"], ["b", "differs by 2 %"]],
                              "caption", verdict_column=1),
                        Figure(png, "a line")]),
        Section("Two", [Paragraph("end")]),
    ])


def test_html_is_self_contained_and_escaped(doc):
    text = render_html(doc)
    assert "<b>not markup</b>" not in text and "&lt;b&gt;not markup&lt;/b&gt;" in text
    srcs = re.findall(r'src="data:image/png;base64,([^"]+)"', text)
    assert len(srcs) == 1
    assert base64.b64decode(srcs[0]) == doc.figures()[0].path.read_bytes()
    assert "http://" not in text and "https://" not in text
    assert 'class="good"' in text and 'class="bad"' in text


def test_pdf_has_one_page_per_section_at_least(doc, tmp_path):
    out = tmp_path / "r.pdf"
    write_pdf(doc, out)
    data = out.read_bytes()
    assert data.startswith(b"%PDF")
    assert len(re.findall(rb"/Type /Page[^s]", data)) >= 2


def test_failed_run_leaves_the_old_report_untouched(tmp_path):
    out = tmp_path / "report"
    out.mkdir()
    (out / MARKER).write_text("")
    (out / "report.html").write_text("old")
    with pytest.raises(RuntimeError):
        with staged_folder(out) as stage:
            (stage / "report.html").write_text("half")
            raise RuntimeError("boom")
    assert (out / "report.html").read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["report"]


def test_successful_run_replaces_the_report(tmp_path):
    out = tmp_path / "report"
    (out / "figures").mkdir(parents=True)
    (out / MARKER).write_text("")
    (out / "figures" / "stale.png").write_text("old")
    with staged_folder(out) as stage:
        (stage / "report.html").write_text("new")
    assert sorted(p.name for p in out.iterdir()) == [MARKER, "report.html"]
    assert [p.name for p in tmp_path.iterdir()] == ["report"]


def test_output_that_is_a_file_is_an_error_before_work(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    with pytest.raises(ConfigError) as info:
        with staged_folder(f):
            pytest.fail("must not start")
    assert info.value.field == "--out"


def test_progress_names_steps_and_quiet_is_silent():
    buf = io.StringIO()
    p = Progress(2, stream=buf)
    with p.step("servo model"):
        pass
    assert "[ 1/2] servo model" in buf.getvalue()
    quiet = io.StringIO()
    with Progress(1, quiet=True, stream=quiet).step("x"):
        pass
    assert quiet.getvalue() == ""


def _png_unfiltered(rows: bytes, width: int, height: int, colours: int) -> np.ndarray:
    """Pixels from PNG-filtered rows (PNG spec 9.2, the filters a predictor-15 PDF image
    stream carries): each row is a filter byte and ``width * colours`` bytes."""
    raw, stride = zlib.decompress(rows), width * colours
    previous, pixels = bytearray(stride), bytearray()
    for y in range(height):
        kind, line = raw[y * (stride + 1)], raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)]
        row = bytearray(stride)
        for x in range(stride):
            left = row[x - colours] if x >= colours else 0
            up = previous[x]
            upper_left = previous[x - colours] if x >= colours else 0
            if kind == 4:  # Paeth
                p = left + up - upper_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - upper_left)
                predicted = left if pa <= pb and pa <= pc else (up if pb <= pc else upper_left)
            else:  # none, sub, up, average
                predicted = (0, left, up, (left + up) // 2)[kind]
            row[x] = (line[x] + predicted) % 256
        pixels += row
        previous = row
    return np.frombuffer(bytes(pixels), dtype=np.uint8).reshape(height, width, colours)


def _pdf_images(data: bytes) -> list[tuple[bytes, bytes]]:
    """(dictionary, stream bytes) of every image XObject of a PDF written by reportlab."""
    images = []
    for m in re.finditer(rb"<<((?:(?!>>\s*stream).)*?/Subtype /Image.*?)>>\s*stream\r?\n", data,
                         re.S):
        length = int(re.search(rb"/Length (\d+)", m[1])[1])
        images.append((m[1], data[m.end():m.end() + length]))
    return images


def test_pdf_embeds_a_figure_png_as_it_is_its_pixels_unchanged(tmp_path):
    """The report's figures (RGB PNGs of hcctrl.plotting.save_figure) go into the PDF as their
    own compressed rows with the PNG predictor declared, not decoded and compressed again:
    decoded as a PDF reader does, the image is the PNG's pixels, bit for bit."""
    from PIL import Image

    from hcctrl.plotting import new_figure, save_figure

    fig = new_figure(1.5, 1.0)
    ax = fig.add_subplot()
    ax.plot(np.linspace(0, 1, 50), np.sin(np.linspace(0, 6, 50)), label="sine")
    ax.legend()
    png = tmp_path / "sine.png"
    save_figure(fig, png)
    out = tmp_path / "r.pdf"
    write_pdf(Document("T", "s", [Section("One", [Figure(png, "a sine")])]), out)
    (dictionary, stream), = _pdf_images(out.read_bytes())
    pixels = np.asarray(Image.open(png))
    height, width, colours = pixels.shape
    assert b"/Predictor 15" in dictionary and b"/DeviceRGB" in dictionary
    assert re.search(rb"/Columns %d\b" % width, dictionary)
    np.testing.assert_array_equal(_png_unfiltered(stream, width, height, colours), pixels)


def test_pdf_takes_a_png_with_alpha_through_reportlab(doc, tmp_path):
    """A PNG the PDF cannot take as it is (here matplotlib's RGBA) is still embedded, by
    reportlab's own conversion (without the PNG predictor)."""
    out = tmp_path / "r.pdf"
    write_pdf(doc, out)
    images = _pdf_images(out.read_bytes())
    assert images and all(b"/Predictor" not in d for d, _ in images)
