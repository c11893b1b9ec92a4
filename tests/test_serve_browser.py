"""drivetrain serve end to end: a real headless Chromium driven by Selenium.

The page runs on 127.0.0.1 on a free port in a thread of the test process and
is always stopped. Skipped, with the reason, where Chromium, its driver,
Selenium or Dash is missing (``.ci/run`` installs them).
"""

import importlib.util
import json
import shutil
import time

import pytest

from drivetrain.cli import main

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
_missing = [name for name, ok in (
    ("chromium", CHROMIUM), ("chromedriver (Debian: chromium-driver)", CHROMEDRIVER),
    ("selenium", importlib.util.find_spec("selenium")),
    ("dash (the serve extra)", importlib.util.find_spec("dash"))) if not ok]
pytestmark = pytest.mark.skipif(
    bool(_missing), reason=f"browser tests need {', '.join(_missing)}: apt-get install "
    "chromium chromium-driver; pip install -e '.[test]'")

#: Longest wait for the page to settle. [s]
WAIT = 30.0


@pytest.fixture(scope="module")
def server():
    from drivetrain.serve.app import ServerThread, create_app

    srv = ServerThread(create_app(), "127.0.0.1", 0, quiet=True).start()
    try:
        yield srv
    finally:
        srv.stop()


@pytest.fixture(scope="module")
def downloads(tmp_path_factory):
    return tmp_path_factory.mktemp("downloads")


@pytest.fixture(scope="module")
def browser(downloads):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu",
                "--disable-dev-shm-usage", "--window-size=1400,1800"):
        options.add_argument(arg)
    options.binary_location = CHROMIUM
    options.add_experimental_option("prefs", {
        "download.default_directory": str(downloads),
        "download.prompt_for_download": False})
    driver = webdriver.Chrome(options=options, service=Service(CHROMEDRIVER))
    try:
        driver.execute_cdp_cmd("Page.setDownloadBehavior",
                               {"behavior": "allow", "downloadPath": str(downloads)})
        yield driver
    finally:
        driver.quit()


def field_selector(name, kind="field"):
    """CSS selector of a form element (Dash writes a dict id as sorted JSON)."""
    return f"""[id='{json.dumps({"name": name, "type": kind}, separators=(",", ":"))}']"""


def wait_for(predicate, what):
    end = time.monotonic() + WAIT
    while time.monotonic() < end:
        try:
            value = predicate()
        except Exception:  # the page is still rendering
            value = None
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def status(driver):
    return driver.find_element("id", "status").text


def ratio_table(driver):
    rows = driver.find_elements("css selector", "#ratios tbody tr")
    return [[td.text for td in r.find_elements("tag name", "td")] for r in rows]


def measure(driver, quantity):
    for r in driver.find_elements("css selector", "#measures tbody tr"):
        cells = [td.text for td in r.find_elements("tag name", "td")]
        if cells[0] == quantity:
            return cells
    raise AssertionError(f"no row {quantity!r}")


def open_page(driver, server):
    driver.get(server.url)
    wait_for(lambda: status(driver).startswith("up to date"), "the first result")


def set_field(driver, name, text):
    from selenium.webdriver.common.keys import Keys

    before = status(driver)
    box = driver.find_element("css selector", field_selector(name))
    box.send_keys(Keys.CONTROL, "a")
    box.send_keys(Keys.DELETE)
    box.send_keys(text, Keys.TAB)  # the form commits a field on Tab or Enter
    return before


def run_cli(args, capsys):
    with pytest.raises(SystemExit) as exc:
        main(args)
    out = capsys.readouterr()
    assert exc.value.code == 0, out.err
    return out.out


def cli_ratio_rows(path, capsys):
    """Gear, gearbox and overall ratio as ``drivetrain design --json`` gives them."""
    args = ["design", "--json"] + ([str(path)] if path else [])
    d = json.loads(run_cli(args, capsys))["ratio_design"]
    return [[str(i + 1), f"{g:.3f}", f"{o:.3f}"] for i, (g, o) in
            enumerate(zip(d["gearbox_ratios"], d["overall_ratios"], strict=True))]


def cli_time_0_100(path, capsys):
    return json.loads(run_cli(["simulate", "accel", str(path), "--json"],
                              capsys))["time_0_100"]


def test_page_loads_the_default_car(browser, server, capsys):
    open_page(browser, server)
    assert "built-in default vehicle" in browser.find_element("tag name", "header").text
    mass = browser.find_element("css selector", field_selector("vehicle.mass_kg"))
    assert float(mass.get_attribute("value")) == 1200
    rows = ratio_table(browser)
    assert [r[:3] for r in rows] == cli_ratio_rows(None, capsys)
    assert len(browser.find_elements("css selector", ".js-plotly-plot")) == 4


def test_six_gears_give_the_cli_ratios_and_0_100(browser, server, tmp_path, capsys):
    from drivetrain.io.vehicle import default_inputs, dumps_toml

    open_page(browser, server)
    five = ratio_table(browser)
    t_five = measure(browser, "0–100 km/h")[2]
    set_field(browser, "design.number_of_gears", "6")
    wait_for(lambda: len(ratio_table(browser)) == 6, "six rows in the ratio table")
    six = ratio_table(browser)
    assert six[:5] != five
    inputs = default_inputs()
    car = tmp_path / "six.toml"
    car.write_text(dumps_toml(type(inputs)(**{**inputs.__dict__, "design": {
        **inputs.design, "number_of_gears": 6}})))
    assert [r[:3] for r in six] == cli_ratio_rows(car, capsys)
    t_six = measure(browser, "0–100 km/h")[2]
    assert t_six != t_five
    assert t_six == f"{cli_time_0_100(car, capsys):.2f}"
    # ... and the design report of drivetrain design shows the same time
    report = tmp_path / "r.html"
    run_cli(["design", str(car), "-o", str(report)], capsys)
    assert f"<td>0–100 km/h</td><td>{t_six}</td>" in report.read_text()


def test_invalid_mass_shows_the_message_and_keeps_the_result(browser, server, tmp_path,
                                                               capsys):
    open_page(browser, server)
    good = ratio_table(browser)
    t_good = measure(browser, "0–100 km/h")[2]
    set_field(browser, "vehicle.mass_kg", "-5")
    wait_for(lambda: status(browser).startswith("error"), "the error message")
    # the file reader's own message for the same value
    bad = tmp_path / "bad.toml"
    from drivetrain.io.vehicle import default_inputs, dumps_toml

    bad.write_text(dumps_toml(default_inputs()).replace("mass_kg = 1200.0",
                                                        "mass_kg = -5"))
    with pytest.raises(SystemExit):
        main(["design", str(bad), "--json"])
    reader = capsys.readouterr().err.strip().removeprefix(f"error: {bad}: ")
    assert reader.startswith("vehicle.mass_kg = -5")
    shown = status(browser)
    assert shown.startswith(f"error: form: {reader.split(' = ')[0]}")
    assert reader.split(": ", 1)[1] in shown  # the same rule
    row_error = browser.find_element(
        "css selector", field_selector("vehicle.mass_kg", "ferr")).text
    assert "must be in [50, 100000] kg" in row_error and "\n" not in row_error
    row = browser.find_element("css selector",
                               field_selector("vehicle.mass_kg", "frow"))
    assert "invalid" in row.get_attribute("class").split()
    assert ratio_table(browser) == good  # the last good result stays
    assert measure(browser, "0–100 km/h")[2] == t_good
    set_field(browser, "vehicle.mass_kg", "1300")
    wait_for(lambda: status(browser).startswith("up to date"), "a result again")
    assert measure(browser, "0–100 km/h")[2] != t_good


def test_pin_compares_designs(browser, server):
    open_page(browser, server)
    browser.find_element("id", "pin").click()
    wait_for(lambda: len(measure(browser, "0–100 km/h")) == 5, "the pinned column")
    set_field(browser, "design.number_of_gears", "6")
    wait_for(lambda: len(ratio_table(browser)) == 6, "six gears")
    now, pinned, diff = wait_for(
        lambda: (lambda c: c[2:] if c[3] != c[2] else None)(measure(browser,
                                                                    "0–100 km/h")),
        "a difference")
    assert float(diff) == pytest.approx(float(now) - float(pinned), abs=1e-9)
    names = browser.execute_script(
        "return document.getElementById('graph-traction').querySelector('.js-plotly-plot')"
        ".data.map(t => t.name)")
    assert "pinned design" in names and "gear 6" in names


def test_downloaded_toml_reruns_to_the_same_results(browser, server, downloads, capsys):
    open_page(browser, server)
    set_field(browser, "design.number_of_gears", "6")
    wait_for(lambda: len(ratio_table(browser)) == 6, "six gears")
    page = ratio_table(browser)
    t_page = measure(browser, "0–100 km/h")[2]
    for old in downloads.glob("*"):
        old.unlink()
    browser.find_element("id", "get-toml").click()
    path = wait_for(lambda: next(iter(downloads.glob("vehicle*.toml")), None),
                    "the downloaded file")
    wait_for(lambda: path.stat().st_size > 0 and not list(downloads.glob("*.crdownload")),
             "the download to finish")
    assert [r[:3] for r in page] == cli_ratio_rows(path, capsys)
    assert t_page == f"{cli_time_0_100(path, capsys):.2f}"


def test_html_report_download(browser, server, downloads):
    open_page(browser, server)
    for old in downloads.glob("*"):
        old.unlink()
    browser.find_element("id", "get-report").click()
    path = wait_for(lambda: next(iter(downloads.glob("drivetrain-report*.html")), None),
                    "the report")
    wait_for(lambda: "</html>" in path.read_text(errors="replace"), "the whole report")
    assert "Gear-ratio design" in path.read_text()


def shown_traces(driver, name):
    """(name, x, y) of each trace plotly draws in the page's figure `name`."""
    return driver.execute_script(
        f"return document.getElementById('graph-{name}').querySelector('.js-plotly-plot')"
        ".data.map(t => [t.name, t.x, t.y])")


def test_patched_figures_are_the_servers_figures(browser, server):
    """The figures the page patches (only what changed is sent) end up as the
    figures the server draws for the same design, trace by trace."""
    from drivetrain.io.vehicle import default_inputs, inputs_to_dict
    from drivetrain.serve import figures, form, model

    values, kind = form.form_values(inputs_to_dict(default_inputs()))
    open_page(browser, server)
    # a whole figure, then a patch of it, then a patch of the patch (and gear 6)
    for change in ({"vehicle.mass_kg": 1300}, {"vehicle.mass_kg": 1250},
                   {"design.number_of_gears": 6}):
        (key, value), = change.items()
        set_field(browser, key, str(value))
        values = {**values, **change}
        project = model.evaluate(values, kind, full=False).project
        for name, make in figures.FIGURES.items():
            want = [[t.get("name"), t["x"], t["y"]] for t in make(project)["data"]]
            wait_for(lambda n=name, w=want: shown_traces(browser, n) == w,
                     f"the {name} figure for {change}")


def test_later_sections_open_on_demand_and_follow_the_design(browser, server):
    open_page(browser, server)
    later = browser.find_element("id", "later")
    assert "Pick a tab" in later.text and not later.find_elements("tag name", "table")
    browser.find_element(
        "xpath", "//*[contains(@class, 'tab') and normalize-space()="
        "'Tooth numbers (sec. 4.4)']").click()
    rows = wait_for(lambda: later.find_elements("css selector", "table tbody tr"),
                    "the tooth-number table")
    first = rows[0].text
    set_field(browser, "design.number_of_gears", "6")  # the open tab follows
    wait_for(lambda: len(ratio_table(browser)) == 6, "six gears")
    wait_for(lambda: "gear 6" in later.find_element("css selector", "table").text
             and later.find_element("css selector", "table tbody tr").text != first,
             "the tooth numbers of six gears")
