"""The baseline report in a real headless browser (Chromium through Selenium): it loads without
console errors, every figure is displayed, and the verdict and headline numbers are on the
first screen of a 1280x800 window.

Skipped, saying why, where Chromium, chromedriver or Selenium is missing (`.ci/run` installs
them, so CI runs it).
"""

from __future__ import annotations

import shutil

import pytest

# the page fixture asks for the session's baseline report only once a browser is found
# (getfixturevalue, which the conftest's grouping by fixture name cannot see): in its group
pytestmark = pytest.mark.xdist_group("baseline_report")
VIEWPORT = (1280, 800)  # a laptop screen [CSS px]
BROWSERS = ("chromium", "chromium-browser", "google-chrome")


def _browser_and_driver() -> tuple[str, str]:
    browser = next((p for p in map(shutil.which, BROWSERS) if p), None)
    driver = shutil.which("chromedriver")
    if browser is None or driver is None:
        pytest.skip("no headless browser: needs Chromium and chromedriver on PATH "
                    "(Debian: apt-get install chromium chromium-driver)")
    return browser, driver


@pytest.fixture(scope="module")
def page(request):
    """The report opened in headless Chromium at the viewport size, with its console log."""
    browser, driver_path = _browser_and_driver()
    webdriver = pytest.importorskip("selenium.webdriver",
                                    reason="Selenium is not installed (the test extra has it)")
    from selenium.webdriver.chrome.service import Service

    baseline_report = request.getfixturevalue("baseline_report")  # built only with a browser
    options = webdriver.ChromeOptions()
    options.binary_location = browser
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                f"--window-size={VIEWPORT[0]},{VIEWPORT[1]}"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(driver_path), options=options)
    try:
        driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", {
            "width": VIEWPORT[0], "height": VIEWPORT[1], "deviceScaleFactor": 1,
            "mobile": False})
        driver.get((baseline_report / "report.html").resolve().as_uri())
        driver.execute_script("return document.readyState")  # get() waits for the load event
        yield driver
    finally:
        driver.quit()


def test_page_loads_without_console_errors(page):
    errors = [e for e in page.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert errors == []
    assert page.title == "hcctrl design report"


def test_every_figure_is_displayed(page, request):
    from selenium.webdriver.common.by import By

    figures = request.getfixturevalue("baseline_report") / "figures"  # after page: may skip
    images = page.find_elements(By.CSS_SELECTOR, "figure img")
    assert len(images) == len(list(figures.glob("*.png")))
    for img in images:
        loaded = page.execute_script(
            "return arguments[0].complete && arguments[0].naturalWidth > 0", img)
        assert loaded, img.get_attribute("alt")
        assert img.is_displayed() and img.size["width"] > 100, img.get_attribute("alt")


def _box(page, selector: str) -> dict:
    return page.execute_script(
        "const r = document.querySelector(arguments[0]).getBoundingClientRect();"
        "return {top: r.top, bottom: r.bottom, viewport: window.innerHeight};", selector)


def test_summary_verdict_and_headline_numbers_are_on_the_first_screen(page):
    page.execute_script("window.scrollTo(0, 0)")
    summary = _box(page, "#summary")
    assert summary["viewport"] == VIEWPORT[1]
    assert 0 <= summary["top"] < VIEWPORT[1] / 4  # the summary comes first
    verdict = _box(page, "#summary .verdict")
    assert verdict["bottom"] <= VIEWPORT[1]
    headline = _box(page, "#summary table")
    assert headline["bottom"] <= VIEWPORT[1]
    text = page.find_element("css selector", "#summary .verdict").text
    assert text.startswith(("PASS", "FAIL"))
