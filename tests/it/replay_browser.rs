//! `replay.html` in a real headless Chromium, driven through WebDriver
//! (Debian's `chromium` and `chromium-driver`): no errors on the console;
//! after seeking to a time, the page's ship count and crossing counter are
//! the run's own; a screenshot is taken and is not blank.
//!
//! Without `chromedriver` on the PATH the test says so and stops, unless
//! `FAIRWAY_REQUIRE_BROWSER` is set (as `.ci/run` sets it once it has
//! installed the browser): then it fails. `FAIRWAY_UPDATE_SCREENSHOT=1`
//! writes the screenshot to `output/reference/replay/replay.png`.

use std::io::{Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use crate::common::fairway_ok;

fn on_path(name: &str) -> Option<PathBuf> {
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|p| p.join(name))
            .find(|p| p.is_file())
    })
}

/// One HTTP/1.1 request to the driver, its JSON answer.
fn request(port: u16, method: &str, path: &str, body: Option<&Value>) -> Result<Value, String> {
    let mut stream = TcpStream::connect(("127.0.0.1", port)).map_err(|e| e.to_string())?;
    stream.set_read_timeout(Some(Duration::from_secs(120))).ok();
    let body = body.map(Value::to_string).unwrap_or_default();
    write!(
        stream,
        "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )
    .map_err(|e| e.to_string())?;
    // Read the head, then exactly its Content-Length (the driver may keep
    // the connection open), or chunks to the last.
    let mut raw = Vec::new();
    let mut buf = [0u8; 65536];
    let head_end = loop {
        if let Some(at) = raw.windows(4).position(|w| w == b"\r\n\r\n") {
            break at + 4;
        }
        let n = stream.read(&mut buf).map_err(|e| e.to_string())?;
        if n == 0 {
            return Err("connection closed in the head".into());
        }
        raw.extend_from_slice(&buf[..n]);
    };
    let head = String::from_utf8_lossy(&raw[..head_end]).to_ascii_lowercase();
    let length = head.lines().find_map(|l| {
        l.strip_prefix("content-length:")
            .and_then(|v| v.trim().parse::<usize>().ok())
    });
    let chunked = head.contains("transfer-encoding: chunked");
    loop {
        let have = raw.len() - head_end;
        let done = match length {
            Some(n) => have >= n,
            None => !chunked || raw.ends_with(b"0\r\n\r\n"),
        };
        if done {
            break;
        }
        let n = stream.read(&mut buf).map_err(|e| e.to_string())?;
        if n == 0 {
            break;
        }
        raw.extend_from_slice(&buf[..n]);
    }
    let rest = String::from_utf8_lossy(&raw[head_end..]).to_string();
    let body = if chunked {
        let mut out = String::new();
        let mut rest = rest.as_str();
        while let Some((size, tail)) = rest.split_once("\r\n") {
            let n = usize::from_str_radix(size.trim(), 16).map_err(|e| e.to_string())?;
            if n == 0 {
                break;
            }
            out.push_str(&tail[..n]);
            rest = &tail[n + 2..];
        }
        out
    } else {
        rest
    };
    serde_json::from_str(&body).map_err(|e| format!("{e}: {body}"))
}

struct Driver {
    child: Child,
    port: u16,
    session: String,
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = request(
            self.port,
            "DELETE",
            &format!("/session/{}", self.session),
            None,
        );
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Driver {
    fn start(driver: &Path, chromium: Option<&Path>) -> Driver {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let child = Command::new(driver)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("chromedriver starts");
        let started = Instant::now();
        while request(port, "GET", "/status", None)
            .ok()
            .and_then(|v| v["value"]["ready"].as_bool())
            != Some(true)
        {
            assert!(
                started.elapsed() < Duration::from_secs(30),
                "chromedriver did not get ready"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        let mut options = json!({
            "args": ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1200,800"]
        });
        if let Some(binary) = chromium {
            options["binary"] = json!(binary.display().to_string());
        }
        let answer = request(
            port,
            "POST",
            "/session",
            Some(&json!({"capabilities": {"alwaysMatch": {
                "browserName": "chrome",
                "goog:chromeOptions": options,
                "goog:loggingPrefs": {"browser": "ALL"}
            }}})),
        )
        .expect("a session");
        let session = answer["value"]["sessionId"]
            .as_str()
            .unwrap_or_else(|| panic!("no session: {answer}"))
            .to_string();
        Driver {
            child,
            port,
            session,
        }
    }

    fn call(&self, method: &str, path: &str, body: Option<&Value>) -> Value {
        let answer = request(
            self.port,
            method,
            &format!("/session/{}{path}", self.session),
            body,
        )
        .unwrap_or_else(|e| panic!("{method} {path}: {e}"));
        assert!(
            answer["value"].get("error").is_none(),
            "{method} {path}: {answer}"
        );
        answer["value"].clone()
    }

    fn script(&self, script: &str, args: Value) -> Value {
        self.call(
            "POST",
            "/execute/sync",
            Some(&json!({"script": script, "args": args})),
        )
    }
}

fn base64_decode(text: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    };
    let clean: Vec<u8> = text
        .bytes()
        .filter(|c| !c.is_ascii_whitespace() && *c != b'=')
        .collect();
    let mut out = Vec::with_capacity(clean.len() * 3 / 4);
    for chunk in clean.chunks(4) {
        let v: Vec<u32> = chunk.iter().map(|&c| u32::from(value(c))).collect();
        let n = v.iter().fold(0, |acc, x| acc << 6 | x) << (6 * (4 - v.len()));
        out.extend(&n.to_be_bytes()[1..v.len()]);
    }
    out
}

/// The run's own numbers at `t_s`: ships present (entered, not exited)
/// and crossings of the gate at `gate_m`.
/// chromedriver and chromium on the PATH, for the browser test of `what`;
/// `None` (the test skipped, and said) without chromedriver, unless
/// `FAIRWAY_REQUIRE_BROWSER` is set, as in CI.
fn browser(what: &str) -> Option<(PathBuf, Option<PathBuf>)> {
    let Some(driver) = on_path("chromedriver") else {
        assert!(
            std::env::var_os("FAIRWAY_REQUIRE_BROWSER").is_none(),
            "FAIRWAY_REQUIRE_BROWSER is set but chromedriver is not on the PATH"
        );
        eprintln!(
            "SKIPPED the browser test of {what}: no chromedriver on the PATH \
             (apt-get install chromium chromium-driver)"
        );
        return None;
    };
    Some((driver, on_path("chromium")))
}

fn run_numbers(dir: &Path, t_s: f64, gate_m: f64) -> (usize, usize) {
    let mut ships = csv::Reader::from_path(dir.join("ships.csv")).unwrap();
    let present = ships
        .deserialize::<std::collections::HashMap<String, String>>()
        .map(Result::unwrap)
        .filter(|r| {
            let entered: f64 = r["entered_s"].parse().unwrap();
            let exit = r["exit_s"].parse::<f64>().ok();
            entered <= t_s && exit.is_none_or(|e| e > t_s)
        })
        .count();
    let mut gates = csv::Reader::from_path(dir.join("ship_gates.csv")).unwrap();
    let crossed = gates
        .deserialize::<std::collections::HashMap<String, String>>()
        .map(Result::unwrap)
        .filter(|r| {
            r["gate_m"].parse::<f64>().unwrap() == gate_m && r["t_s"].parse::<f64>().unwrap() <= t_s
        })
        .count();
    (present, crossed)
}

#[test]
fn the_replay_shows_the_runs_own_numbers_in_a_real_browser() {
    let Some((driver, chromium)) = browser("replay.html") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    fairway_ok(&[
        "run",
        "--set",
        "time.measure_h=0.5",
        "--replay",
        "--out",
        run.to_str().unwrap(),
    ]);
    let page = run.join("replay.html");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "the page must fetch nothing"
    );
    let browser = Driver::start(&driver, chromium.as_deref());
    browser.call(
        "POST",
        "/url",
        Some(&json!({"url": format!("file://{}", page.display())})),
    );
    let manifest: Value =
        serde_json::from_slice(&std::fs::read(run.join("manifest.json")).unwrap()).unwrap();
    let gate_m = manifest["scenario"]["measure"]["gate_x_m"]
        .as_f64()
        .unwrap();
    for t in [600.0, 1500.0, 2700.0] {
        let state = browser.script("return window.replay.seek(arguments[0]);", json!([t]));
        let t_s = state["t_s"].as_f64().unwrap();
        assert!(t_s <= t && t - t_s < 10.0 + 1e-6, "seek({t}) went to {t_s}");
        let (present, crossed) = run_numbers(&run, t_s, gate_m);
        assert!(present > 10, "{present} ships at {t_s} s");
        assert_eq!(state["ships"], json!(present), "ships at {t_s} s: {state}");
        assert_eq!(state["shown_ships"], json!(present), "{state}");
        assert_eq!(
            state["crossings"][0],
            json!(crossed),
            "crossings at {t_s} s: {state}"
        );
        assert_eq!(state["shown_crossings"][0], json!(crossed), "{state}");
    }
    let errors = browser.script("return window.replay.errors;", json!([]));
    assert_eq!(errors, json!([]), "errors on the page");
    let log = request(
        browser.port,
        "POST",
        &format!("/session/{}/se/log", browser.session),
        Some(&json!({"type": "browser"})),
    )
    .expect("the browser's log");
    let severe: Vec<&Value> = log["value"]
        .as_array()
        .map(|a| a.iter().filter(|e| e["level"] == "SEVERE").collect())
        .unwrap_or_default();
    assert!(severe.is_empty(), "console errors: {severe:?}");
    // Near the gate, 2 km across, for a picture that shows hulls and areas.
    browser.script(
        "window.replay.seek(arguments[0]); window.replay.view(arguments[1], 0, 2000); return 0;",
        json!([2700.0, gate_m]),
    );
    let png = base64_decode(browser.call("GET", "/screenshot", None).as_str().unwrap());
    let decoder = png::Decoder::new(std::io::Cursor::new(&png));
    let mut reader = decoder.read_info().unwrap();
    let mut pixels = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut pixels).unwrap();
    let channels = info.color_type.samples();
    let pixels = &pixels[..info.buffer_size()];
    let colours: std::collections::HashSet<&[u8]> = pixels.chunks(channels).collect();
    let background = &pixels[..channels];
    let differing = pixels.chunks(channels).filter(|p| *p != background).count();
    assert!(
        info.width >= 800 && info.height >= 600,
        "{}×{}",
        info.width,
        info.height
    );
    assert!(colours.len() > 20, "{} colours: blank?", colours.len());
    assert!(
        differing * 10 > pixels.len() / channels,
        "only {differing} pixels differ from the first"
    );
    if std::env::var_os("FAIRWAY_UPDATE_SCREENSHOT").is_some() {
        let out = Path::new(env!("CARGO_MANIFEST_DIR")).join("output/reference/replay");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("replay.png"), &png).unwrap();
    }
}

/// On a two-way canal with a one-way stretch: the page counts the run's
/// meetings up to each time, and the stretch shows each direction's turn
/// and its clearing in turn over a cycle, as the run gave them.
#[test]
fn the_replay_shows_meetings_and_whose_turn_a_one_way_section_is() {
    let Some((driver, chromium)) = browser("a two-way replay") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    fairway_ok(&[
        "run",
        "scenarios/one-way-canal.toml",
        "--set",
        "time.measure_h=0.5",
        "--replay",
        "--out",
        run.to_str().unwrap(),
    ]);
    let meetings: Vec<f64> = csv::Reader::from_path(run.join("meetings.csv"))
        .unwrap()
        .deserialize::<std::collections::HashMap<String, String>>()
        .map(|r| r.unwrap())
        .filter(|r| r["kind"] == "meeting")
        .map(|r| r["t_s"].parse().unwrap())
        .collect();
    let browser = Driver::start(&driver, chromium.as_deref());
    let page = run.join("replay.html");
    browser.call(
        "POST",
        "/url",
        Some(&json!({"url": format!("file://{}", page.display())})),
    );
    let mut states = std::collections::BTreeSet::new();
    // Every 100 s over the last hour: a fixed 600 s green each way and
    // clearances of about 400 s make a cycle of about 2 000 s.
    for k in 0..36 {
        let t = 1800.0 + 100.0 * k as f64;
        let state = browser.script("return window.replay.seek(arguments[0]);", json!([t]));
        let t_s = state["t_s"].as_f64().unwrap();
        let met = meetings.iter().filter(|&&m| m <= t_s).count();
        assert_eq!(
            state["meetings"],
            json!(met),
            "meetings by {t_s} s: {state}"
        );
        let turn = state["one_way"][0].as_u64().unwrap();
        let shown = state["shown_one_way"].as_str().unwrap();
        let words = ["down ships' turn", "up ships' turn", "clearing"][turn as usize];
        assert!(shown.contains(words), "{shown} at {t_s} s, turn {turn}");
        states.insert(turn);
    }
    assert_eq!(
        states.len(),
        3,
        "down, up and clearing all seen: {states:?}"
    );
    let errors = browser.script("return window.replay.errors;", json!([]));
    assert_eq!(errors, json!([]), "errors on the page");
}

#[test]
fn the_replay_shows_each_ferry_while_it_crosses() {
    let Some((driver, chromium)) = browser("a replay with ferries") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    fairway_ok(&[
        "run",
        "scenarios/ferry-strait.toml",
        "--set",
        "time.measure_h=1.0",
        "--replay",
        "--out",
        run.to_str().unwrap(),
    ]);
    let crossings: Vec<(f64, f64)> = csv::Reader::from_path(run.join("crossings.csv"))
        .unwrap()
        .deserialize::<std::collections::HashMap<String, String>>()
        .map(|r| r.unwrap())
        .filter_map(|r| Some((r["departed_s"].parse().ok()?, r["arrived_s"].parse().ok()?)))
        .filter(|(d, a): &(f64, f64)| d.is_finite() && a.is_finite())
        .collect();
    assert!(!crossings.is_empty());
    let browser = Driver::start(&driver, chromium.as_deref());
    let page = run.join("replay.html");
    browser.call(
        "POST",
        "/url",
        Some(&json!({"url": format!("file://{}", page.display())})),
    );
    let mut seen = 0;
    for k in 0..70 {
        let t = 60.0 * k as f64;
        let state = browser.script("return window.replay.seek(arguments[0]);", json!([t]));
        let t_s = state["t_s"].as_f64().unwrap();
        // A ferry is in the frame of every step end from the one it left at
        // to the one before it arrived.
        let crossing = crossings
            .iter()
            .filter(|(d, a)| *d <= t_s && t_s < *a)
            .count();
        assert_eq!(state["ferries"], json!(crossing), "at {t_s} s: {state}");
        seen += crossing;
    }
    assert!(seen > 0, "no frame caught a ferry crossing");
    let errors = browser.script("return window.replay.errors;", json!([]));
    assert_eq!(errors, json!([]), "errors on the page");
}

#[test]
fn a_replay_made_later_is_the_one_the_run_would_have_written() {
    let dir = tempfile::tempdir().unwrap();
    let (with, without) = (dir.path().join("with"), dir.path().join("without"));
    let args = [
        "--set",
        "time.measure_h=0.25",
        "--set",
        "fairway.length_m=3000",
    ];
    let run = |out: &Path, replay: bool| {
        let mut a = vec!["run"];
        a.extend(args);
        if replay {
            a.push("--replay");
        }
        a.extend(["--out", out.to_str().unwrap()]);
        fairway_ok(&a);
    };
    run(&with, true);
    run(&without, false);
    assert!(!without.join("replay.html").exists());
    fairway_ok(&["replay", without.to_str().unwrap()]);
    let (a, b) = (
        std::fs::read(with.join("replay.html")).unwrap(),
        std::fs::read(without.join("replay.html")).unwrap(),
    );
    assert!(a.len() > 10_000);
    assert!(a == b, "the later replay differs from the run's own");
    // Again: it replaces its own page.
    fairway_ok(&["replay", without.to_str().unwrap()]);
    // A file it did not write is kept.
    std::fs::write(without.join("replay.html"), "my notes").unwrap();
    let out = crate::common::fairway(&["replay", without.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(without.join("replay.html")).unwrap(),
        "my notes"
    );
    // Not a run's folder.
    let out = crate::common::fairway(&["replay", dir.path().to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is not a run's output folder"));
}
