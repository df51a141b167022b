#!/usr/bin/env python3
"""End-to-end test of grlc in headless Chromium, driven through chromedriver's W3C WebDriver API.

From an empty page it builds the pendulum SARSA configuration (cfg/pendulum/sarsa_tc.yaml) by
clicking and typing, checks that a wrong value is reported at its parameter, saves the file, runs
it with grld from the page until the learning curve is complete, and compares the saved
configuration with the reference one as grld resolves both (grld --dry-run --print). Then, on a
copy of the reference, it adds a visualizer/file and two visualizations in the tree, runs it and
checks that their pictures appear on the page while it runs, refresh, and are not blank.

Screenshots of each stage are kept in --artifacts. Exits 77 (ctest SKIP_RETURN_CODE) when
chromium or chromedriver is missing. Standard library only.
"""
import argparse
import base64
import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

SKIP = 77


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(predicate, timeout, what):
    end = time.time() + timeout
    last = None
    while time.time() < end:
        try:
            last = predicate()
            if last:
                return last
        except Exception as e:  # noqa: BLE001 - retried until the timeout
            last = e
        time.sleep(0.1)
    raise AssertionError("timed out waiting for %s (last: %r)" % (what, last))


class WebDriver:
    """The few W3C WebDriver commands the test needs."""

    ELEMENT = "element-6066-11e4-a52e-4f735466cecf"

    def __init__(self, url):
        self.url = url
        self.session = None

    def call(self, method, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(self.url + path, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=60) as r:
                return json.loads(r.read().decode() or "{}").get("value")
        except urllib.error.HTTPError as e:
            detail = e.read().decode()
            raise RuntimeError("WebDriver %s %s failed: %s" % (method, path, detail)) from None

    def start(self, binary, args):
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": binary, "args": args}}}}
        value = self.call("POST", "/session", caps)
        self.session = value["sessionId"]

    def s(self, path):
        return "/session/%s%s" % (self.session, path)

    def quit(self):
        if self.session:
            try:
                self.call("DELETE", self.s(""))
            except Exception:  # noqa: BLE001 - the browser may be gone already
                pass

    def go(self, url):
        self.call("POST", self.s("/url"), {"url": url})

    def find(self, css):
        v = self.call("POST", self.s("/element"), {"using": "css selector", "value": css})
        return v[self.ELEMENT]

    def find_all(self, css):
        v = self.call("POST", self.s("/elements"), {"using": "css selector", "value": css})
        return [e[self.ELEMENT] for e in v]

    def click(self, element):
        self.call("POST", self.s("/element/%s/click" % element), {})

    def clear(self, element):
        self.call("POST", self.s("/element/%s/clear" % element), {})

    def type(self, element, text):
        self.call("POST", self.s("/element/%s/value" % element), {"text": text})

    def text(self, element):
        return self.call("GET", self.s("/element/%s/text" % element))

    def attribute(self, element, name):
        return self.call("GET", self.s("/element/%s/attribute/%s" % (element, name)))

    def script(self, source, *args):
        return self.call("POST", self.s("/execute/sync"), {"script": source, "args": list(args)})

    def screenshot(self, path):
        data = self.call("GET", self.s("/screenshot"))
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))


def css_path(path):
    return '[data-path="%s"]' % path


class Page:
    def __init__(self, driver, artifacts):
        self.d = driver
        self.artifacts = artifacts
        self.shots = 0

    def shot(self, name):
        self.shots += 1
        self.d.screenshot(os.path.join(self.artifacts, "%02d-%s.png" % (self.shots, name)))

    def row(self, path):
        return wait_for(lambda: self.d.find(".param" + css_path(path)), 10, "parameter " + path)

    def choose(self, path, value):
        """Picks an option of the object selector of a parameter ('new:TYPE' or 'ref:PATH')."""
        css = ".param%s > .line select option[value=\"%s\"]" % (css_path(path), value)
        option = wait_for(lambda: self.d.find(css), 10, "option %s of %s" % (value, path))
        # Bring the row into view, open the selector, pick the option.
        self.d.script("arguments[0].scrollIntoView({block: 'center'});", {WebDriver.ELEMENT: option})
        self.d.click(option)
        if value.startswith("new:"):
            wait_for(lambda: self.d.find(".object%s" % css_path(path)), 10, "object at " + path)

    def field(self, path):
        """The text in the field of a parameter as the page shows it now (None: no field)."""
        return self.d.script("const e = document.querySelector(arguments[0]); return e ? e.value : null;",
                             ".param%s > .line input" % css_path(path))

    def set(self, path, text):
        """Types a value into the text field of a parameter, again until the field shows it (the
        page may re-render while the keys arrive, on a loaded machine)."""
        css = ".param%s > .line input" % css_path(path)

        def typed():
            field = self.d.find(css)
            self.d.script("arguments[0].scrollIntoView({block: 'center'});", {WebDriver.ELEMENT: field})
            self.d.clear(field)
            self.d.type(field, text)
            return self.field(path) == text
        wait_for(typed, 10, "%r in the input of %s" % (text, path))

    def pick(self, path, value):
        """Clicks one of the offered choices (provided values, earlier parameters), again until
        the field shows it (a click can land while the page re-renders)."""
        css = ".param%s .choice[data-value=\"%s\"]" % (css_path(path), value)

        def picked():
            if self.field(path) == value:
                return True
            chip = self.d.find(css)
            self.d.script("arguments[0].scrollIntoView({block: 'center'});", {WebDriver.ELEMENT: chip})
            self.d.click(chip)
            return self.field(path) == value
        wait_for(picked, 10, "choice %s of %s" % (value, path))

    def status(self):
        return self.d.text(self.d.find("#status"))

    def settle(self, ok=None, timeout=30):
        """Waits until validation of the last change is back; returns the status line."""
        def done():
            s = self.status()
            if s.startswith("validating") or s.startswith("loading"):
                return None
            if ok is True and not s.startswith("valid"):
                return None
            return s
        return wait_for(done, timeout, "validation" + (" to pass" if ok else ""))


def build_sarsa(page):
    """cfg/pendulum/sarsa_tc.yaml, entered parameter by parameter."""
    e = "experiment"
    for name, value in [("runs", "1"), ("trials", "2000"), ("steps", "0"), ("rate", "0"),
                        ("test_interval", "10"), ("output", "pendulum_sarsa_tc")]:
        page.set(e + "/" + name, value)
    env = e + "/environment"
    page.choose(env, "new:environment/modeled")
    page.choose(env + "/model", "new:model/dynamical")
    page.set(env + "/model/control_step", "0.03")
    page.set(env + "/model/integration_steps", "5")
    page.choose(env + "/model/dynamics", "new:dynamics/pendulum")
    page.choose(env + "/task", "new:task/pendulum/swingup")
    page.set(env + "/task/timeout", "2.99")
    page.set(env + "/task/randomization", "0")
    page.shot("environment")

    agent = e + "/agent"
    page.choose(agent, "new:agent/td")
    policy = agent + "/policy"
    page.choose(policy, "new:mapping/policy/value/q")
    page.choose(policy + "/discretizer", "new:discretizer/uniform")
    page.pick(policy + "/discretizer/min", env + "/task/action_min")
    page.pick(policy + "/discretizer/max", env + "/task/action_max")
    page.set(policy + "/discretizer/steps", "[3]")
    page.choose(policy + "/projector", "new:projector/tile_coding")
    tc = policy + "/projector"
    for name, value in [("tilings", "16"), ("memory", "8388608"), ("safe", "0"),
                        ("resolution", "[0.31415, 3.1415, 3]"), ("wrapping", "[6.283, 0, 0]")]:
        page.set(tc + "/" + name, value)
    rep = policy + "/representation"
    page.choose(rep, "new:representation/parameterized/linear")
    page.set(rep + "/init_min", "[0]")
    page.set(rep + "/init_max", "[1]")
    page.pick(rep + "/memory", tc + "/memory")
    page.set(rep + "/outputs", "1")
    page.choose(policy + "/sampler", "new:sampler/epsilon_greedy")
    page.set(policy + "/sampler/epsilon", "[0.05]")

    pred = agent + "/predictor"
    page.choose(pred, "new:predictor/sarsa")
    # A wrong value first: the error must show at the parameter.
    page.set(pred + "/alpha", "fast")
    status = page.settle()
    row = page.row(pred + "/alpha")
    err = page.d.text(page.d.find(".param%s .err" % css_path(pred + "/alpha")))
    klass = page.d.attribute(row, "class")
    assert "error" in klass.split(), "alpha row not marked as an error: %r (status %r)" % (klass, status)
    assert "fast" in err, "error at alpha does not name the value: %r" % err
    page.shot("error-at-alpha")
    page.set(pred + "/alpha", "0.2")
    page.set(pred + "/gamma", "0.97")
    page.set(pred + "/lambda", "0.65")
    page.choose(pred + "/projector", "ref:" + tc)
    page.choose(pred + "/representation", "ref:" + rep)
    page.choose(pred + "/trace", "new:trace/enumerated/replacing")

    test = e + "/test_agent"
    page.choose(test, "new:agent/fixed")
    page.choose(test + "/policy", "new:mapping/policy/value/q")
    page.choose(test + "/policy/discretizer", "ref:" + policy + "/discretizer")
    page.choose(test + "/policy/projector", "ref:" + tc)
    page.choose(test + "/policy/representation", "ref:" + rep)
    page.choose(test + "/policy/sampler", "new:sampler/greedy")


def resolved(grld, path, cwd):
    out = subprocess.run([grld, "--dry-run", "--print", "--quiet", path], cwd=cwd,
                         capture_output=True, text=True, timeout=120)
    if out.returncode != 0:
        raise AssertionError("grld cannot load %s: %s" % (path, out.stderr))
    return out.stdout


def add_top_level(page, name, type_name):
    """Adds a top-level object with the form under the tree."""
    d = page.d
    d.clear(d.find("#add-name"))
    d.type(d.find("#add-name"), name)
    option = d.find('#add-type option[value="%s"]' % type_name)
    d.script("arguments[0].scrollIntoView({block: 'center'});", {WebDriver.ELEMENT: option})
    d.click(option)
    d.click(d.find("#add-btn"))
    wait_for(lambda: d.find(".object.top" + css_path(name)), 10, "top-level object " + name)


# For each loaded picture of the run pane: its size and (up to 64) distinct colours of its
# decoded pixels.
PICTURE_PIXELS = """
const out = [];
for (const fig of document.querySelectorAll('#pictures figure')) {
  const img = fig.querySelector('img');
  if (!img || !img.complete || !img.naturalWidth) continue;
  const c = document.createElement('canvas');
  c.width = img.naturalWidth;
  c.height = img.naturalHeight;
  const g = c.getContext('2d');
  g.drawImage(img, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  const colours = new Set();
  for (let i = 0; i < d.length && colours.size < 64; i += 4) colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
  out.push({title: fig.dataset.title, loaded: Number(fig.dataset.loaded), src: img.src,
            width: img.naturalWidth, height: img.naturalHeight, colours: colours.size});
}
return out;
"""


def png_size(data):
    """Width and height from a PNG's IHDR chunk."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def visualizations(args, driver, processes, reference):
    """Opens the pendulum configuration, adds a visualizer and two visualizations in the tree,
    runs it and checks that their pictures appear on the page while it runs and are not blank."""
    config = os.path.join(args.artifacts, "visual.yaml")
    shutil.copy(reference, config)
    grlc = subprocess.Popen([args.grlc, config, "--port", "0", "--grld", args.grld],
                            cwd=args.artifacts, stdout=subprocess.PIPE, text=True)
    processes.append(grlc)
    base = grlc.stdout.readline().split("at ", 1)[1].split()[0]
    driver.go(base)
    page = Page(driver, args.artifacts)
    page.shots = 20
    page.settle(ok=True, timeout=60)
    types = [driver.attribute(o, "value") for o in driver.find_all("#add-type option")]
    shown = [t for t in types if t.startswith("visualization/")]
    assert len(shown) >= 18, "the type list offers %d visualizations: %r" % (len(shown), shown)
    assert "visualizer/file" in types, "the type list offers no visualizer/file"

    # Long enough that the run cannot end before its pictures are checked (it is stopped then).
    page.set("experiment/trials", "1000000")
    add_top_level(page, "visualizer", "visualizer/file")
    page.set("visualizer/output", "pictures")
    page.set("visualizer/interval", "0.25")
    page.set("visualizer/height", "200")
    add_top_level(page, "visualization", "visualization/pendulum")
    # A provided signal is offered like a defined object.
    page.choose("visualization/state", "ref:experiment/environment/state")
    add_top_level(page, "value", "visualization/field/policy/value")
    page.choose("value/policy", "ref:experiment/test_agent/policy")
    page.set("value/points", "1024")
    page.choose("value/state", "ref:experiment/state")
    status = page.settle(ok=True, timeout=60)
    page.shot("visualizations-added")
    print("visualizations added:", status)

    state_of = lambda: driver.attribute(driver.find("#run-state"), "data-state")  # noqa: E731
    driver.click(driver.find("#run"))
    wait_for(lambda: state_of() in ("running", "finished", "failed"), 30, "the run to start")

    def pictures_while_running():
        if state_of() != "running":
            raise AssertionError("the run ended (%s) before its pictures were shown: %s" % (
                state_of(), driver.text(driver.find("#run-log"))))
        shown = driver.script(PICTURE_PIXELS)
        titles = {p["title"] for p in shown}
        # Both visualizations, and at least one refreshed since it first appeared.
        if {"visualization", "value"} <= titles and any(p["loaded"] >= 2 for p in shown):
            return shown
        return None

    shown = wait_for(pictures_while_running, 120, "pictures on the page during the run")
    page.shot("visualizations-running")
    for p in shown:
        assert p["height"] == 200, "picture %s is %dx%d" % (p["title"], p["width"], p["height"])
        assert p["colours"] >= 3, "picture %s is blank (%d colours)" % (p["title"], p["colours"])
        # The server sends the file the visualizer wrote, a PNG of that size.
        with urllib.request.urlopen(p["src"], timeout=30) as r:
            assert r.headers["Content-Type"] == "image/png", r.headers["Content-Type"]
            assert png_size(r.read()) == (p["width"], p["height"])
    print("pictures shown while running:",
          ", ".join("%s %dx%d (%d colours, %d loads)" % (p["title"], p["width"], p["height"],
                                                          p["colours"], p["loaded"]) for p in shown))
    on_disk = os.listdir(os.path.join(args.artifacts, "pictures"))
    assert {"visualization.png", "value.png"} <= set(on_disk), on_disk
    driver.click(driver.find("#stop"))
    wait_for(lambda: state_of() == "stopped", 60, "the run to stop")
    page.shot("visualizations-stopped")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grlc", required=True)
    ap.add_argument("--grld", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--artifacts", required=True)
    args = ap.parse_args()

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    chromedriver = shutil.which("chromedriver")
    if not chromium or not chromedriver:
        print("SKIP: chromium and chromedriver are needed (Debian: chromium chromium-driver)")
        return SKIP

    shutil.rmtree(args.artifacts, ignore_errors=True)
    os.makedirs(args.artifacts)
    saved = os.path.join(args.artifacts, "sarsa_tc.yaml")
    reference = os.path.join(args.source, "cfg", "pendulum", "sarsa_tc.yaml")

    processes = []
    driver = None
    try:
        grlc = subprocess.Popen([args.grlc, saved, "--port", "0", "--grld", args.grld],
                                cwd=args.artifacts, stdout=subprocess.PIPE, text=True)
        processes.append(grlc)
        line = grlc.stdout.readline()
        assert "http://127.0.0.1:" in line, "grlc did not print its address: %r" % line
        url = line.split("at ", 1)[1].split()[0]

        port = free_port()
        cd = subprocess.Popen([chromedriver, "--port=%d" % port],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        processes.append(cd)
        driver = WebDriver("http://127.0.0.1:%d" % port)
        wait_for(lambda: driver.call("GET", "/status")["ready"], 30, "chromedriver")
        profile = os.path.join(args.artifacts, "profile")
        driver.start(chromium, ["--headless=new", "--no-sandbox", "--disable-gpu",
                                "--disable-dev-shm-usage", "--window-size=1500,1100",
                                "--user-data-dir=" + profile])
        driver.go(url)
        page = Page(driver, args.artifacts)
        wait_for(lambda: "add an experiment" in page.status(), 30, "the empty page")
        assert driver.find_all("#tree .object") == [], "the page is not empty"
        page.shot("empty")

        driver.clear(driver.find("#add-name"))
        driver.type(driver.find("#add-name"), "experiment")
        driver.click(driver.find('#add-type option[value="experiment/online_learning"]'))
        driver.click(driver.find("#add-btn"))
        page.row("experiment/environment")
        page.shot("experiment")

        build_sarsa(page)
        status = page.settle(ok=True, timeout=60)
        page.shot("complete")
        print("validation:", status)

        driver.click(driver.find("#save"))
        wait_for(lambda: page.status().startswith("saved"), 30, "the save")
        assert os.path.exists(saved), "no saved file"
        mine, theirs = resolved(args.grld, saved, args.artifacts), resolved(args.grld, reference, args.artifacts)
        if mine != theirs:
            with open(os.path.join(args.artifacts, "saved.resolved.yaml"), "w") as f:
                f.write(mine)
            with open(os.path.join(args.artifacts, "reference.resolved.yaml"), "w") as f:
                f.write(theirs)
            raise AssertionError("the saved configuration differs from sarsa_tc.yaml once resolved "
                                 "(see saved/reference.resolved.yaml in %s)" % args.artifacts)
        print("saved configuration matches cfg/pendulum/sarsa_tc.yaml")

        driver.click(driver.find("#run"))
        wait_for(lambda: driver.attribute(driver.find("#run-state"), "data-state") == "running" or
                 driver.attribute(driver.find("#run-state"), "data-state") == "finished", 30, "the run to start")
        # Part of the curve while it runs.
        wait_for(lambda: int(driver.attribute(driver.find("#curve"), "data-points") or 0) >= 5 or
                 driver.attribute(driver.find("#run-state"), "data-state") != "running", 120, "curve points")
        page.shot("running")
        state = wait_for(lambda: driver.attribute(driver.find("#run-state"), "data-state")
                         if driver.attribute(driver.find("#run-state"), "data-state") != "running" else None,
                         480, "the run to finish")
        page.shot("finished")
        run_text = driver.text(driver.find("#run-state"))
        assert state == "finished", "the run ended as %r: %s\n%s" % (
            state, run_text, driver.text(driver.find("#run-log")))
        points = int(driver.attribute(driver.find("#curve"), "data-points"))
        # 2000 trials with a test after every 10 learning trials: one reported test episode per 11.
        output = os.path.join(args.artifacts, "pendulum_sarsa_tc-0.txt")
        assert os.path.exists(output), "grld wrote no %s" % output
        with open(output) as f:
            rows = [l for l in f if l.strip() and not l.startswith("#")]
        assert points == len(rows), "the curve has %d points, the output file %d rows" % (points, len(rows))
        assert points > 100, "only %d points on the curve" % points
        print("run finished: %s; %d points on the learning curve" % (run_text, points))

        # Run again, long enough that it cannot finish by itself first, and stop it from the page.
        page.set("experiment/trials", "1000000")
        page.settle(ok=True, timeout=60)
        state_of = lambda: driver.attribute(driver.find("#run-state"), "data-state")  # noqa: E731
        driver.click(driver.find("#run"))
        wait_for(lambda: state_of() == "running" and
                 int(driver.attribute(driver.find("#curve"), "data-points") or 0) >= 1, 120,
                 "the second run to report an episode")
        driver.click(driver.find("#stop"))
        wait_for(lambda: state_of() == "stopped", 60, "the run to stop")
        page.shot("stopped")
        print("second run stopped:", driver.text(driver.find("#run-state")))

        # An existing file opens as its tree and validates.
        other = subprocess.Popen([args.grlc, reference, "--port", "0", "--grld", args.grld],
                                 cwd=args.artifacts, stdout=subprocess.PIPE, text=True)
        processes.append(other)
        driver.go(other.stdout.readline().split("at ", 1)[1].split()[0])
        page.settle(ok=True, timeout=60)
        objects = len(driver.find_all("#tree .object"))
        with open(reference) as f:
            definitions = sum(1 for l in f if l.strip().startswith("type:"))
        assert objects == definitions, "%d objects shown, the file defines %d" % (objects, definitions)
        page.shot("loaded")
        print("cfg/pendulum/sarsa_tc.yaml opens with its %d objects and validates" % objects)

        visualizations(args, driver, processes, reference)
        return 0
    finally:
        if driver:
            driver.quit()
        shutil.rmtree(os.path.join(args.artifacts, "profile"), ignore_errors=True)
        for p in reversed(processes):
            p.terminate()
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()


if __name__ == "__main__":
    sys.exit(main())
