"""The web pages of the shipped reports, opened in a real browser (Debian's headless Chromium
through chromium-driver and python3-selenium).

Pages: the paper suite with its update timing (the README's main job), the 1600-run Monte Carlo
sweep and a tuning with a budget front. For each, with JavaScript on: no console error, every
chart's canvas has drawn (pixels that are not background), every sidebar link leads to an
element, each table has the rows the report implies (counted here from report.json, not from
the page), a click on a header sorts, the controller filter hides the other controllers, the
log button redraws. With JavaScript off: the tables and the static figures show and no canvas
exists. A screenshot of each page, both ways, goes to CTRLBENCH_BUILD_DIR/web_page_screenshots.

CTest sets CTRLBENCH_EXECUTABLE, CTRLBENCH_SOURCE_DIR and CTRLBENCH_BUILD_DIR
(tests/CMakeLists.txt)."""

import json
import os
import pathlib
import shutil
import subprocess

import pytest
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select

EXECUTABLE = os.environ["CTRLBENCH_EXECUTABLE"]
SOURCE_DIR = pathlib.Path(os.environ["CTRLBENCH_SOURCE_DIR"])
BUILD_DIR = pathlib.Path(os.environ["CTRLBENCH_BUILD_DIR"])
WORK = BUILD_DIR / "web_page_browser"
SCREENSHOTS = BUILD_DIR / "web_page_screenshots"


def ctrlbench(*args):
    subprocess.run([EXECUTABLE, *map(str, args)], check=True, stdout=subprocess.DEVNULL)


@pytest.fixture(scope="session")
def pages():
    """Builds each shipped page once: name -> (index.html, the JSON it was made from)."""
    shutil.rmtree(WORK, ignore_errors=True)
    WORK.mkdir(parents=True)
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    suites = SOURCE_DIR / "benchmarks" / "suites"
    out = {}
    paper = WORK / "paper"
    ctrlbench("run", suites / "paper.json", "--out", paper, "--quiet")
    ctrlbench("timing", suites / "paper.json", "--report", paper, "--passes", 2)
    ctrlbench("html", paper / "report.json")
    out["paper"] = (paper / "index.html", json.loads((paper / "report.json").read_text()))
    mc = WORK / "monte-carlo"
    ctrlbench("run", suites / "monte-carlo.json", "--out", mc, "--quiet", "--jobs", 2)
    ctrlbench("html", mc / "report.json")
    out["monte-carlo"] = (mc / "index.html", json.loads((mc / "report.json").read_text()))
    tuning = WORK / "tuning"
    ctrlbench("tune", SOURCE_DIR / "tests" / "data" / "tuning_known_front.json", "--out", tuning)
    out["tuning"] = (tuning / "index.html", json.loads((tuning / "tuned.json").read_text()))
    return out


def browser(javascript=True):
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1400,1800",
                     "--disable-dev-shm-usage"):
        options.add_argument(argument)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    if not javascript:
        options.add_experimental_option(
            "prefs", {"profile.managed_default_content_settings.javascript": 2})
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


@pytest.fixture(scope="module")
def driver():
    d = browser()
    yield d
    d.quit()


@pytest.fixture(scope="module")
def driver_without_javascript():
    d = browser(javascript=False)
    yield d
    d.quit()


def open_page(driver, page):
    driver.get(page.as_uri())
    driver.get_log("browser")  # what an earlier page left
    return driver


def full_screenshot(driver, name):
    """The whole page, not only the window (Chrome's DevTools capture beyond the viewport)."""
    import base64
    metrics = driver.execute_cdp_cmd("Page.getLayoutMetrics", {})
    size = metrics["cssContentSize"]
    shot = driver.execute_cdp_cmd("Page.captureScreenshot", {
        "format": "png", "captureBeyondViewport": True,
        "clip": {"x": 0, "y": 0, "width": size["width"], "height": min(size["height"], 16000),
                 "scale": 1}})
    (SCREENSHOTS / f"{name}.png").write_bytes(base64.b64decode(shot["data"]))


def non_background_pixels(driver, charts="figure.chart"):
    """Per canvas of the charts `charts` selects: how many pixels are neither transparent nor
    white."""
    return driver.execute_script("""
        return Array.from(document.querySelectorAll(arguments[0] + ' canvas')).map(function (c) {
          const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
          let n = 0;
          for (let i = 0; i < d.length; i += 4) {
            if (d[i + 3] > 0 && !(d[i] > 250 && d[i + 1] > 250 && d[i + 2] > 250)) n++;
          }
          return n;
        });""", charts)


def table_rows(driver, heading_id):
    """The body rows of the table under the heading with this id."""
    return driver.execute_script("""
        const h = document.getElementById(arguments[0]);
        if (!h) return -1;
        let el = h.nextElementSibling;
        while (el && !el.querySelector('table') && el.tagName !== 'TABLE') el = el.nextElementSibling;
        const table = el.tagName === 'TABLE' ? el : el.querySelector('table');
        return table.tBodies[0].rows.length;""", heading_id)


def expected_tables(name, data):
    """Heading id -> rows, from the report (or tuning) itself."""
    if name == "tuning":
        tables = {}
        for section in data["sections"]:
            # a row with the tuned gains and one with the defaults, per controller
            tables[f"section-{section['id']}-held-out"] = 2 * len(section["controllers"])
        return tables
    listed = [r for r in data["runs"] if "sweep" not in r]
    controllers = {r["controller"]["type"] for r in data["runs"]}
    tables = {}
    if listed:
        tables["table-runs"] = len(listed)
    if len(controllers) > 1:
        tables["table-controllers"] = len(controllers)
    bounds = [c for c, e in data.get("bound_summary", {}).items() if e["declared_bound"] is not None]
    if bounds:
        tables["bound"] = len(bounds)
    if "aggregates" in data:
        tables["table-groups"] = sum(len(g["groups"]) for g in data["aggregates"])
    if "timing" in data:
        tables["table-timing"] = len(data["timing"])  # one row per controller timed
    return tables


PAGES = ["paper", "monte-carlo", "tuning"]


@pytest.mark.parametrize("name", PAGES)
def test_page_with_javascript(name, pages, driver):
    page, data = pages[name]
    open_page(driver, page)
    driver.execute_script("window.scrollTo(0, 0)")

    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == [], errors

    charts = driver.find_elements(By.CSS_SELECTOR, "figure.chart")
    pixels = non_background_pixels(driver)
    assert len(pixels) == len(charts), "every chart has one canvas"
    assert all(n > 200 for n in pixels), pixels
    if name == "paper":
        # the bound check, and 2 groups x (e1, e2, u1, u2)
        assert len(charts) == 1 + 8
    if name == "monte-carlo":
        # the bound check, and one distribution chart per default metric per grouping
        assert len(charts) == 1 + 4 * len(data["aggregates"])
        assert len(driver.find_elements(By.CSS_SELECTOR, "svg.box-plot")) == len(charts) - 1

    links = driver.execute_script("""
        return Array.from(document.querySelectorAll('nav a[href^="#"]')).map(function (a) {
          return [a.getAttribute('href'), !!document.getElementById(a.getAttribute('href').slice(1))];
        });""")
    assert links, "the sidebar has links"
    assert [href for href, found in links if not found] == []

    for heading, rows in expected_tables(name, data).items():
        if rows is None:
            continue
        assert table_rows(driver, heading) == rows, heading
    if name == "paper":
        assert "table-timing" in expected_tables(name, data)
        runs = driver.find_elements(By.CSS_SELECTOR, "section[id^='run-']")
        assert len(runs) == len(data["runs"])
    full_screenshot(driver, name)


def test_sorting_and_filter(pages, driver):
    page, data = pages["monte-carlo"]
    open_page(driver, page)
    # The comparison by controller, sorted by its first numeric column.
    header = driver.find_element(By.CSS_SELECTOR, "#table-controllers + .table-wrap th.num")
    column = driver.execute_script("return arguments[0].cellIndex", header)
    for direction in ("ascending", "descending"):
        header.click()
        assert header.get_attribute("aria-sort") == direction
        values = driver.execute_script("""
            const t = arguments[0].closest('table');
            return Array.from(t.tBodies[0].rows).map(r => r.cells[arguments[1]].getAttribute('data-value'))
              .filter(v => v !== null).map(Number);""", header, column)
        assert len(values) > 1
        assert values == sorted(values, reverse=direction == "descending")

    select = Select(driver.find_element(By.ID, "filter-controller"))
    select.select_by_visible_text("pd")
    shown = driver.execute_script("""
        return Array.from(document.querySelectorAll('#table-controllers + .table-wrap tbody tr'))
          .filter(r => !r.hidden).map(r => r.getAttribute('data-controller'));""")
    assert shown == ["pd"]
    legend_shown = driver.execute_script("""
        const f = document.querySelector('figure.chart');
        return Array.from(f.querySelectorAll('.u-legend .u-series')).slice(1)
          .filter(s => !s.classList.contains('u-off')).map(s => s.textContent);""")
    assert len(legend_shown) == 1 and legend_shown[0].startswith("pd")
    select.select_by_visible_text("all")
    assert all(not r.get_attribute("hidden") for r in
               driver.find_elements(By.CSS_SELECTOR, "#table-controllers + .table-wrap tbody tr"))


def test_log_scale_and_zoom(pages, driver):
    page, _ = pages["paper"]
    open_page(driver, page)
    # The first time-series chart (the bound check comes before it and has no log button).
    first = "section[id^='figures-'] figure.chart"
    figure = driver.find_element(By.CSS_SELECTOR, first)
    before = non_background_pixels(driver, first)[0]
    button = figure.find_element(By.XPATH, ".//button[starts-with(text(), 'log')]")
    button.click()
    assert button.get_attribute("aria-pressed") == "true"
    assert figure.get_attribute("data-scale") == "log"
    after = non_background_pixels(driver, first)[0]
    assert after > 200 and after != before
    # Values under the cursor: the legend shows each run's value at the pointed time.
    over = figure.find_element(By.CSS_SELECTOR, ".u-over")
    ActionChains(driver).move_to_element_with_offset(over, 20, 0).perform()
    values = [v.text for v in figure.find_elements(By.CSS_SELECTOR, ".u-legend .u-value")]
    assert len(values) == 4 and all(v not in ("", "-") for v in values), values
    # A drag over the left quarter zooms in: the hover time under the same offset gets smaller.
    time_before = float(values[0])
    ActionChains(driver).move_to_element_with_offset(over, -over.size["width"] // 2 + 5, 0) \
        .click_and_hold().move_by_offset(over.size["width"] // 4, 0).release().perform()
    ActionChains(driver).move_to_element_with_offset(over, 20, 0).perform()
    time_after = float(figure.find_elements(By.CSS_SELECTOR, ".u-legend .u-value")[0].text)
    assert time_after < time_before
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == [], errors


@pytest.mark.parametrize("name", PAGES)
def test_page_without_javascript(name, pages, driver_without_javascript):
    page, data = pages[name]
    d = open_page(driver_without_javascript, page)
    assert d.find_elements(By.TAG_NAME, "canvas") == []
    tables = d.find_elements(By.CSS_SELECTOR, "main table")
    assert tables and all(t.is_displayed() for t in tables[:5])
    for heading, rows in expected_tables(name, data).items():
        if rows is not None:
            assert table_rows(d, heading) == rows, heading
    statics = d.find_elements(By.CSS_SELECTOR, "figure.chart .static-figure svg")
    assert len(statics) == len(d.find_elements(By.CSS_SELECTOR, "figure.chart"))
    assert all(s.is_displayed() for s in statics[:3])
    assert all(s.get_attribute("aria-label") for s in statics)
    full_screenshot(d, name + "-no-javascript")
