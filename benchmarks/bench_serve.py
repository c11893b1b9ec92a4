"""Latency of the design page ``drivetrain serve`` in a real browser (issue 19).

Run: ``python benchmarks/bench_serve.py [--changes N] [--screenshot PATH]``.
Serves the page of the default car on 127.0.0.1 (a free port, in this
process), opens it in headless Chromium through Selenium at 1400 px width and
types N >= 8 new vehicle masses (1010, 1020, … kg, each committed with Tab),
after one untimed warm-up change. For every change it measures

* in the browser (the page's own clock, ``performance.now()``): from the Tab
  key that commits the field to the first frame after the performance table
  changed ("table"), and to the first frame after the last figure was redrawn
  ("figures"); and, to see where the time goes, to the moment the table's and
  the figures' callback requests were sent and their responses came in (a
  wrapper of ``window.fetch``), and the time plotly's redraws took (the
  synchronous part of each ``Plotly.react``, summed);
* the Selenium wall time from the first keystroke to the new table seen by
  polling (what ``/tmp/latency.py`` measured: it includes the typing);
* on the server, a WSGI wrapper around the Flask app: the time of the
  callback request that returns the table, the time of all callback requests
  of the change (summed; they may overlap) and the bytes of their responses
  and requests.

It prints each figure per change and their medians. Targets (medians): table
<= 200 ms, last figure <= 200 ms. Exits 0 with a message, measuring nothing, where Chromium, its
driver, Selenium or Dash is missing. Never run by the tests.
"""

from __future__ import annotations

import argparse
import importlib.util
import io
import json
import shutil
import statistics
import sys
import threading
import time

import _bench

#: Longest wait for the page to settle. [s]
WAIT = 30.0
#: A change is over once no callback is running and the page has not changed
#: for this long. [s]
QUIET = 0.4

#: Instrumentation of the page: the time of the committing Tab key, and of the
#: first frame after each watched element's last DOM change.
PROBE = """
const d = window.__bench = {commit: null, seen: {}, fetches: []};
document.addEventListener('keydown', e => {
  if (e.key === 'Tab') {
    d.commit = performance.now(); d.seen = {}; d.fetches = []; d.react = [];
  }
}, true);
const fetch0 = window.fetch;
window.fetch = function (url, init) {
  const t0 = performance.now();
  const out = (init && typeof init.body === 'string') ?
    (JSON.parse(init.body).output || '') : '';
  return fetch0.apply(this, arguments).then(r => {
    d.fetches.push([out, t0, performance.now()]);
    return r;
  });
};
const watch = (id, el) => new MutationObserver(() => {
  requestAnimationFrame(() => setTimeout(() => { d.seen[id] = performance.now(); }, 0));
}).observe(el, {subtree: true, childList: true, characterData: true, attributes: true});
watch('table', document.getElementById('measure-table'));
document.querySelectorAll('[id^="graph-"]').forEach(g => watch(g.id, g));
// the synchronous part of each Plotly.react (the page's Graph components call it)
d.react = [];
const react0 = window.Plotly.react;
window.Plotly.react = function () {
  const t0 = performance.now();
  const out = react0.apply(this, arguments);
  d.react.push(performance.now() - t0);
  return out;
};
"""


def missing():
    """What the benchmark needs and is not installed (names for the message)."""
    from shutil import which

    need = [("chromium", which("chromium") or which("chromium-browser")),
            ("chromedriver (Debian: chromium-driver)", which("chromedriver")),
            ("selenium", importlib.util.find_spec("selenium")),
            ("dash (the serve extra)", importlib.util.find_spec("dash"))]
    return [name for name, ok in need if not ok]


class Recorder:
    """WSGI wrapper timing the Dash callback requests and counting their bytes."""

    def __init__(self, wsgi_app):
        self.wsgi_app = wsgi_app
        self.lock = threading.Lock()
        self.calls = []  # (output, seconds, request bytes, response bytes)
        self.active = 0

    def __call__(self, environ, start_response):
        if not environ.get("PATH_INFO", "").endswith("/_dash-update-component"):
            return self.wsgi_app(environ, start_response)
        body = environ["wsgi.input"].read(int(environ.get("CONTENT_LENGTH") or 0))
        environ["wsgi.input"] = io.BytesIO(body)
        with self.lock:
            self.active += 1
        t0 = time.perf_counter()
        try:
            result = self.wsgi_app(environ, start_response)
            try:
                chunks = list(result)
            finally:
                getattr(result, "close", lambda: None)()
            dt = time.perf_counter() - t0
            try:
                output = json.loads(body).get("output", "?")
            except ValueError:
                output = "?"
            with self.lock:
                self.calls.append((output, dt, len(body), sum(map(len, chunks))))
            return chunks
        finally:
            with self.lock:
                self.active -= 1

    def take(self):
        """The calls recorded since the last take."""
        with self.lock:
            calls, self.calls = self.calls, []
        return calls


def wait_for(predicate, what, timeout=WAIT):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            value = predicate()
        except Exception:  # the page is still rendering
            value = None
        if value:
            return value
        time.sleep(0.02)
    raise RuntimeError(f"timed out waiting for {what}")


def field(driver, name):
    key = json.dumps({"name": name, "type": "field"}, separators=(",", ":"))
    return driver.find_element("css selector", f"[id='{key}']")


def status(driver):
    return driver.find_element("id", "status").text


def table_text(driver):
    return driver.find_element("css selector", "#measures tbody").text


def settle(driver, recorder):
    """Wait until no callback runs and the watched elements stay unchanged."""
    last, since = None, time.monotonic()
    while time.monotonic() - since < QUIET:
        now = (recorder.active, json.dumps(driver.execute_script(
            "return window.__bench.seen"), sort_keys=True))
        if now != last or recorder.active:
            last, since = now, time.monotonic()
        time.sleep(0.05)


def change_mass(driver, recorder, mass):
    """Type `mass`, commit with Tab; the measured times of the change."""
    from selenium.webdriver.common.keys import Keys

    before = table_text(driver)
    recorder.take()
    box = field(driver, "vehicle.mass_kg")
    t0 = time.monotonic()
    box.send_keys(Keys.CONTROL, "a")
    box.send_keys(Keys.DELETE)
    box.send_keys(str(mass), Keys.TAB)
    wait_for(lambda: table_text(driver) != before
             and status(driver).startswith("up to date"), f"the table for {mass} kg")
    wall = time.monotonic() - t0
    settle(driver, recorder)
    probe = driver.execute_script("return window.__bench")
    calls = recorder.take()
    commit, seen = probe["commit"], probe["seen"]
    graphs = [t for k, t in seen.items() if k.startswith("graph-")]
    table_calls = [c for c in calls if "measure-table.children" in c[0]]
    table_fetch = [f for f in probe["fetches"] if "measure-table.children" in f[0]]
    figure_fetch = [f for f in probe["fetches"] if "graph-speed.figure" in f[0]]
    return {
        "table": (seen["table"] - commit) / 1e3,
        "figures": (max(graphs) - commit) / 1e3 if graphs else float("nan"),
        "redrawn": len(graphs),
        "wall": wall,
        # the table's request: sent after the Tab key, answered after the Tab key
        "sent": (table_fetch[0][1] - commit) / 1e3 if table_fetch else float("nan"),
        "answered": (table_fetch[0][2] - commit) / 1e3 if table_fetch else float("nan"),
        # the figures' request: sent, answered; plotly's redraws (summed)
        "fig_sent": (figure_fetch[0][1] - commit) / 1e3 if figure_fetch else float("nan"),
        "fig_answered": ((figure_fetch[0][2] - commit) / 1e3 if figure_fetch
                         else float("nan")),
        "plotly": sum(probe["react"]) / 1e3,
        "server_table": table_calls[0][1] if table_calls else float("nan"),
        "server_all": sum(c[1] for c in calls),
        "requests": len(calls),
        "response_bytes": sum(c[3] for c in calls),
        "request_bytes": sum(c[2] for c in calls),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--changes", type=int, default=8, help="timed changes (>= 8)")
    ap.add_argument("--screenshot", help="save a 1400 px wide screenshot (PNG) here")
    a = ap.parse_args(argv)
    absent = missing()
    if absent:
        print(f"bench_serve: skipped: needs {', '.join(absent)} (apt-get install "
              "chromium chromium-driver; pip install -e '.[test]')")
        return
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    from drivetrain.serve.app import ServerThread, create_app

    app = create_app()
    recorder = Recorder(app.server.wsgi_app)
    app.server.wsgi_app = recorder
    options = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu",
                "--disable-dev-shm-usage", "--window-size=1400,1800"):
        options.add_argument(arg)
    options.binary_location = shutil.which("chromium") or shutil.which("chromium-browser")
    n = max(8, a.changes)
    rows = []
    with ServerThread(app, "127.0.0.1", 0, quiet=True) as srv:
        driver = webdriver.Chrome(options=options,
                                  service=Service(shutil.which("chromedriver")))
        try:
            t0 = time.monotonic()
            driver.get(srv.url)
            wait_for(lambda: status(driver).startswith("up to date"), "the first result")
            print(f"page loaded in {time.monotonic() - t0:.2f} s (Selenium wall)")
            driver.execute_script(PROBE)
            settle(driver, recorder)
            recorder.take()
            change_mass(driver, recorder, 1005)  # warm-up, untimed
            for k in range(n):
                rows.append(change_mass(driver, recorder, 1010 + 10 * k))
            if a.screenshot:
                driver.set_window_size(1400, 1800)
                height = driver.execute_script(
                    "return document.documentElement.scrollHeight")
                driver.set_window_size(1400, max(1800, int(height)))
                driver.save_screenshot(a.screenshot)
                print(f"screenshot {a.screenshot} (1400 × {height} px)")
        finally:
            driver.quit()
    ms = lambda key: [round(1e3 * r[key]) for r in rows]  # noqa: E731
    med = lambda key: statistics.median(r[key] for r in rows)  # noqa: E731
    for key, label in (("sent", "browser: Tab -> the table's request sent"),
                       ("answered", "browser: Tab -> the table's response in"),
                       ("table", "browser: Tab -> table painted"),
                       ("fig_sent", "browser: Tab -> the figures' request sent"),
                       ("fig_answered", "browser: Tab -> the figures' response in"),
                       ("plotly", "browser: Plotly.react of the figures, summed"),
                       ("figures", "browser: Tab -> last figure painted"),
                       ("wall", "Selenium wall: typing -> table seen"),
                       ("server_table", "server: the table's callback request"),
                       ("server_all", "server: all callback requests, summed")):
        print(f"{label} [ms]: {ms(key)} median {1e3 * med(key):.0f}")
    print(f"figures redrawn per change: {[r['redrawn'] for r in rows]}; callback "
          f"requests per change: {[r['requests'] for r in rows]}")
    print(f"bytes per change: responses {[r['response_bytes'] for r in rows]}, "
          f"requests {[r['request_bytes'] for r in rows]}")
    summ = _bench.Summary(f"bench_serve summary (median of {n} mass changes, "
                          "headless Chromium 1400 px)")
    summ.add("browser: Tab -> table painted", 1e3 * med("table"), "ms", "<= 200 ms",
             1e3 * med("table") <= 200)
    summ.add("browser: Tab -> last figure painted", 1e3 * med("figures"), "ms",
             "<= 200 ms", 1e3 * med("figures") <= 200)
    summ.add("browser: Plotly.react, summed", 1e3 * med("plotly"), "ms")
    summ.add("Selenium wall: typing -> table seen", 1e3 * med("wall"), "ms")
    summ.add("server: the table's callback", 1e3 * med("server_table"), "ms")
    summ.add("server: all callbacks (summed)", 1e3 * med("server_all"), "ms")
    summ.add("response bytes per change", med("response_bytes"), "B")
    summ.add("request bytes per change", med("request_bytes"), "B")
    summ.print()


if __name__ == "__main__":
    sys.exit(main())
