"""The Snakemake report of the smoke run, opened in headless Chromium as a reader opens it.

The report is a single-page application: what a reader sees exists only after its
JavaScript has run. So the checks drive a real browser (Debian's ``chromium`` with its
``chromedriver``, through Selenium): the page renders without console errors, the
scorecard opens as a table and a figure opens as an image with its caption, and a
screenshot of the start page is kept in the working directory (``report_screenshot.png``).

Without Chromium the test is skipped, unless ``RESTITUTION_REQUIRE_BROWSER`` is set, as
``.ci/run`` sets it after installing Chromium.
"""

import os
import shutil
import tempfile

import numpy as np
import pytest

from conftest import output_of, snakemake

pytestmark = pytest.mark.workflow

CHROMIUM, CHROMEDRIVER = shutil.which("chromium"), shutil.which("chromedriver")
# Flags a sandboxed headless Chromium needs here: no GPU, no network beyond the page.
CHROMIUM_FLAGS = ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync",
                  "--window-size=1400,1000")  # fmt: skip


@pytest.fixture(scope="module")
def report(smoke_run):
    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    path = workdir / "results" / "smoke" / "report.html"
    built = snakemake("--report", str(path), workdir=workdir)
    assert built.returncode == 0, output_of(built)
    return path, built


@pytest.fixture(scope="module")
def browser():
    if CHROMIUM is None or CHROMEDRIVER is None:
        if os.environ.get("RESTITUTION_REQUIRE_BROWSER"):
            pytest.fail("chromium and chromedriver are required (apt-get install chromium "
                        "chromium-driver)")  # fmt: skip
        pytest.skip("needs Debian's chromium and chromium-driver (installed by .ci/run)")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    with tempfile.TemporaryDirectory() as profile:
        for flag in (*CHROMIUM_FLAGS, f"--user-data-dir={profile}"):
            options.add_argument(flag)
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
        try:
            yield driver
        finally:
            driver.quit()


def _label(driver, text, timeout=20):
    """The element whose own text is ``text``, once the app has rendered it."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as ec
    from selenium.webdriver.support.ui import WebDriverWait

    xpath = f"//*[normalize-space(text())='{text}']"
    return WebDriverWait(driver, timeout).until(ec.element_to_be_clickable((By.XPATH, xpath)))


def _open(driver, html, *labels):
    """Load the report and click through the menu: category, subcategory, then the eye
    of the one file listed there."""
    from selenium.webdriver.common.by import By

    driver.get(html.as_uri())
    for text in labels:
        _label(driver, text).click()
    eye = driver.find_element(By.CSS_SELECTOR, "a[iconname='eye']")
    eye.click()


def _console_errors(driver):
    return [entry for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]


def test_report_builds_without_markup_errors(report):
    _, built = report
    # docutils reports a caption it cannot parse as "(ERROR/3)" or "(WARNING/2)" and
    # prints it into the page as a system message
    assert "(ERROR/" not in built.stderr and "(WARNING/" not in built.stderr, built.stderr


def test_start_page_renders_without_console_errors(report, browser):
    from PIL import Image

    html, _ = report
    browser.get(html.as_uri())
    for category in ("Ch. 2", "Ch. 3.5", "Scorecard", "Sound peaks (KPZ)", "Atlas"):
        _label(browser, category)
    assert _console_errors(browser) == []
    # next to the run's results, not among them (figures there come as PNG and PDF)
    shot = html.parents[2] / "report_screenshot.png"
    assert browser.save_screenshot(str(shot))
    grey = np.asarray(Image.open(shot).convert("L"), dtype=float)
    assert grey.std() > 10, "the screenshot of the start page is blank"


def test_scorecard_opens_as_a_table(report, browser):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as ec
    from selenium.webdriver.support.ui import WebDriverWait

    html, _ = report
    _open(browser, html, "Scorecard")
    # the report shows an HTML result in a frame of its own
    WebDriverWait(browser, 20).until(
        ec.frame_to_be_available_and_switch_to_it((By.TAG_NAME, "iframe"))
    )
    try:
        table = browser.find_element(By.CSS_SELECTOR, "table.scorecard")
        header = [th.text for th in table.find_elements(By.TAG_NAME, "th")]
        assert header[-2:] == ["verdict", "source"], header
        verdicts = [row.find_elements(By.TAG_NAME, "td")[-2].text
                    for row in table.find_elements(By.CSS_SELECTOR, "tbody tr")]  # fmt: skip
    finally:
        browser.switch_to.default_content()
    assert len(verdicts) > 5 and set(verdicts) <= {"agree", "disagree", "erratum"}, verdicts
    assert _console_errors(browser) == []


@pytest.mark.parametrize(
    ("menu", "caption"),
    [(("Ch. 3.5", "fig_3_10"), "thesis Fig. 3.10"),
     (("Atlas", "stability map"), "Stability map: where each method fails")],
    ids=["fig_3_10", "atlas_stability"],
)  # fmt: skip
def test_a_figure_opens_with_its_caption(report, browser, menu, caption):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    html, _ = report
    _open(browser, html, *menu)

    def shown(driver):
        images = [img for img in driver.find_elements(By.TAG_NAME, "img")
                  if (img.get_attribute("src") or "").startswith("data:image/png")]  # fmt: skip
        width = "return arguments[0].naturalWidth"
        loaded = [img for img in images if driver.execute_script(width, img) > 100]
        return loaded or False

    assert WebDriverWait(browser, 20).until(shown)
    # the caption opens from the file's information button
    browser.find_element(By.CSS_SELECTOR, "a[iconname='information-circle']").click()
    WebDriverWait(browser, 20).until(
        lambda driver: caption in driver.find_element(By.TAG_NAME, "body").text
    )
    assert _console_errors(browser) == []
