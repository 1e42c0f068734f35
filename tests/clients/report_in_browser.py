# SPDX-License-Identifier: MIT
"""The HTML reports in a real browser: Debian's headless Chromium, driven by Selenium, opens each
report's index.html at a 1280x800 viewport and fails on

- a broken image (an <img> that did not load: naturalWidth 0) or a console error;
- a verdict not in the first screen: the first element of class "verdict" (study_report's tally
  of the claims, compare's verdict paragraph) must lie wholly inside the viewport, unscrolled;
- a first figure below a table: the first <img> must show at least FIGURE_SHOWN px in the first
  screen, or come before the first <table> of the page.

Before the real reports it runs the same checks on damaged copies of each (an image path broken,
a big table before the first figure, a tall block before the verdict, a script that logs an
error) and requires each to fail for its own reason: a checker that passes those checks nothing. It saves a screenshot of the first screen of every real report as NAME.png.

    report_in_browser.py <work-dir> NAME=<report-dir> [NAME=<report-dir> ...]
"""

import json
import os
import pathlib
import shutil
import sys
import tempfile

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

VIEWPORT = (1280, 800)  # the first screen of a laptop, in CSS px at device scale 1
# Of the first figure, at least this much (or all of it, when smaller) must be in the first screen:
# its top rows, enough to see that it is a plot.
FIGURE_SHOWN = 150
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"

# Everything the checks need from the page, measured in one call after the load event (which
# waits for every image).
MEASURE = """
const h = window.innerHeight, w = window.innerWidth;
const box = (e) => { const r = e.getBoundingClientRect(); return {top: r.top, bottom: r.bottom, height: r.height, width: r.width}; };
const imgs = Array.from(document.images);
const verdict = document.querySelector('.verdict');
const table = document.querySelector('table');
const first = imgs.length ? imgs[0] : null;
return {
  viewport: [w, h],
  scrolled: [window.scrollX, window.scrollY],
  broken: imgs.filter((i) => !i.complete || i.naturalWidth === 0).map((i) => i.getAttribute('src')),
  images: imgs.length,
  verdict: verdict ? Object.assign(box(verdict), {text: verdict.textContent.trim().slice(0, 160)}) : null,
  figure: first ? Object.assign(box(first), {src: first.getAttribute('src')}) : null,
  figureBeforeTable: first && table ? !!(first.compareDocumentPosition(table) & Node.DOCUMENT_POSITION_FOLLOWING) : null,
  table: table ? box(table) : null,
};
"""


def start_browser(profile):
    """Headless Chromium as the closed network needs it (no background connections), a fresh profile."""
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", f"--user-data-dir={profile}", f"--window-size={VIEWPORT[0]},{VIEWPORT[1]}"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER, log_path=os.path.join(profile, "chromedriver.log")), options=options)
    # The viewport itself, whatever the window decorations: CSS px, device scale 1.
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": VIEWPORT[0], "height": VIEWPORT[1], "deviceScaleFactor": 1, "mobile": False})
    return driver


def check_page(driver, index, screenshot=None):
    """The problems of one page (an empty list when it passes) and the measurements behind them."""
    driver.get_log("browser")  # drop what an earlier page left
    driver.get(index.as_uri())
    m = driver.execute_script(MEASURE)
    console = [e for e in driver.get_log("browser") if e.get("level") == "SEVERE"]
    if screenshot:
        driver.save_screenshot(str(screenshot))
    problems = []
    if m["broken"]:
        problems.append(f"broken image: {', '.join(map(str, m['broken']))} did not load")
    for e in console:
        problems.append(f"console error: {e.get('message', '')[:300]}")
    height = m["viewport"][1]
    v = m["verdict"]
    if v is None:
        problems.append('no verdict: no element of class "verdict" on the page')
    elif not (v["top"] >= 0 and v["bottom"] <= height and v["height"] > 0 and v["text"]):
        problems.append(f"verdict not in the first screen: it spans y = {v['top']:.0f}..{v['bottom']:.0f} px "
                        f"of a {height} px viewport ('{v['text'][:80]}')")
    f = m["figure"]
    if f is None:
        problems.append("no figure: the page has no <img>")
    else:
        shown = min(FIGURE_SHOWN, f["height"])
        in_first_screen = f["height"] > 0 and f["top"] >= 0 and f["top"] + shown <= height
        if not in_first_screen and m["figureBeforeTable"] is False:
            problems.append(f"first figure ({f['src']}) below a table: it starts at y = {f['top']:.0f} px, under the table at "
                            f"y = {m['table']['top']:.0f}..{m['table']['bottom']:.0f} px, out of the {height} px first screen")
    return problems, m


def damaged_copies(report, work):
    """Copies of `report` (its files linked, index.html edited), each with the reason it must fail."""
    html = (report / "index.html").read_text(encoding="utf-8")
    img = html.find("<img ")
    verdict = html.find('class="verdict"')
    if img < 0 or verdict < 0:
        raise SystemExit(f"FAIL: {report}/index.html has no <img> or no class=\"verdict\" to damage")
    src = html.find('src="', img) + len('src="')
    verdict_start = html.rfind("<", 0, verdict)
    big_table = "<table>" + "".join(f"<tr><td>row {i}</td><td>{i * i}</td></tr>" for i in range(60)) + "</table>\n"
    tall_block = '<div style="height:900px">a long preamble</div>\n'
    body = html.find("<body>") + len("<body>")
    damages = {
        "broken_image": ("broken image", html[:src] + "no_such_figure_" + html[src:]),
        "table_before_figure": ("first figure", html[:img] + big_table + html[img:]),
        "verdict_below": ("verdict not in the first screen", html[:verdict_start] + tall_block + html[verdict_start:]),
        "console_error": ("console error",
                          html[:body] + '<script>console.error("a deliberate error of the self-check")</script>' + html[body:]),
    }
    for name, (reason, text) in damages.items():
        copy = work / name
        shutil.rmtree(copy, ignore_errors=True)
        copy.mkdir(parents=True)
        for entry in report.iterdir():
            if entry.name != "index.html":
                (copy / entry.name).symlink_to(entry.resolve())
        (copy / "index.html").write_text(text, encoding="utf-8")
        yield name, reason, copy


def main():
    if len(sys.argv) < 3 or not all("=" in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    work = pathlib.Path(sys.argv[1]).resolve()
    reports = [(a.split("=", 1)[0], pathlib.Path(a.split("=", 1)[1]).resolve()) for a in sys.argv[2:]]
    for name, report in reports:
        if not (report / "index.html").is_file():
            sys.exit(f"FAIL: {name}: no report at {report}/index.html")
    failed = 0
    profile = tempfile.mkdtemp(prefix="chromium-profile-", dir=work)
    driver = start_browser(profile)
    try:
        # The self-check: each damage of each report must fail, and for its own reason.
        for report_name, report in reports:
            for name, reason, copy in damaged_copies(report, work / f"damaged_{report_name}"):
                problems, _ = check_page(driver, copy / "index.html")
                caught = any(p.startswith(reason) for p in problems)
                print(f"{'ok  ' if caught else 'FAIL'} self-check {report_name} {name}: the checker "
                      f"{'finds' if caught else 'misses'} '{reason}' ({'; '.join(problems) or 'no problem found'})")
                failed += not caught
        for name, report in reports:
            shot = work / f"{name}.png"
            problems, m = check_page(driver, report / "index.html", shot)
            v, f = m["verdict"] or {}, m["figure"] or {}
            print(f"{'ok  ' if not problems else 'FAIL'} {name} ({report}/index.html): {m['images']} images, "
                  f"verdict at y = {v.get('top', float('nan')):.0f}..{v.get('bottom', float('nan')):.0f} px, "
                  f"first figure {f.get('src')} at y = {f.get('top', float('nan')):.0f} px, viewport {m['viewport'][0]}x{m['viewport'][1]}; "
                  f"screenshot {shot}")
            for p in problems:
                print(f"     {name}: {p}")
            failed += bool(problems)
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)
    print(json.dumps({"failed": failed}))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
