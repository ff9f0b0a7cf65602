//! `kick study` as a user runs it: the same seed gives the same bytes whatever the thread count,
//! another seed other draws, the CSV has a row per kick, the plots are written, and bad
//! arguments are refused with their range.
#![allow(missing_docs, clippy::unwrap_used, clippy::panic)]

mod support;

use std::process::Command;
use support::kick;

/// `kick ARGS` with `RAYON_NUM_THREADS=threads`: its standard output.
fn study_with_threads(args: &[&str], threads: &str) -> Vec<u8> {
    let out = Command::new(env!("CARGO_BIN_EXE_kick"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

#[test]
fn a_seed_gives_the_same_bytes_on_one_thread_and_on_two_and_another_seed_other_draws() {
    let dir = std::env::temp_dir().join(format!("kick-study-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("kicks.csv");
    let svg = dir.join("plots");
    let args = [
        "study",
        "-n",
        "3",
        "--foot",
        "right,left",
        "--direction",
        "0",
        "--seed",
        "7",
        "--json",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ];
    let one = study_with_threads(&args, "1");
    let csv_one = std::fs::read_to_string(&csv).unwrap();
    let two = study_with_threads(&args, "2");
    let csv_two = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(one, two, "the JSON differs between 1 and 2 threads");
    assert_eq!(csv_one, csv_two, "the CSV differs between 1 and 2 threads");
    // A row per kick, with its seed; both feet kicked.
    let rows: Vec<&str> = csv_one.lines().collect();
    assert_eq!(rows.len(), 1 + 2 * 3, "{csv_one}");
    assert!(rows[0].starts_with("cell,foot,direction_deg"));
    let v: serde_json::Value = serde_json::from_slice(&one).unwrap();
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 2);
    for c in cells {
        assert_eq!(c["kicks"], 3);
        assert!(c["n"].as_u64().unwrap() >= 2, "{c}");
        let mean = c["direction_mean"].as_f64().unwrap();
        assert!(mean.abs() < 10.0, "a straight kick went {mean}°");
        assert!(c["distance_mean"].as_f64().unwrap() > 0.5);
        assert!(c["paper"]["direction_mean"].is_number());
    }
    // The plots.
    for name in ["fig5.svg", "distance.svg"] {
        let text = std::fs::read_to_string(svg.join(name)).unwrap();
        assert!(
            text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
            "{name}"
        );
    }
    // Another seed: other draws (the ball offsets differ), other results.
    let mut other = args;
    other[8] = "8";
    let three = study_with_threads(&other, "2");
    assert_ne!(one, three);
    let csv_three = std::fs::read_to_string(&csv).unwrap();
    let offsets = |csv: &str| -> Vec<String> {
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').nth(10).unwrap().to_owned())
            .collect()
    };
    assert_ne!(offsets(&csv_one), offsets(&csv_three));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_study_arguments_are_refused_with_their_range() {
    for (args, expected) in [
        (vec!["study", "-n", "0"], "1 … 10 000"),
        (
            vec!["study", "--vary", "wind"],
            "ball, servo, model, friction, rolling",
        ),
        (vec!["study", "--direction", "400"], "−180 … 180°"),
        (vec!["study", "--ball", "2,0"], "±1 m"),
        (vec!["study", "--ball", "x"], "x,y in m or auto"),
        (vec!["study", "--duration", "0"], "0 < T ≤ 10 s"),
    ] {
        let out = kick(&args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(expected), "{args:?}: {err}");
    }
}
