//! Motion export for animation tools: BVH, the motion-capture format Blender, Maya and game
//! engines import. Written here, in the kernel, so the page and the command give the same
//! bytes for the same gait.
//!
//! BVH has no comments, so the conventions are stated here and in the README: Y up, the walk goes along +Z, X is the body's left; units are centimetres (what
//! most tools expect of BVH); rotations in degrees. The gait is planar, so every joint turns
//! about the body's lateral axis X: hip flexion (thigh forward) is a negative X rotation,
//! knee flexion a positive one, as the right-hand rule about +X gives. The pelvis never tilts
//! [3.1], so the root's rotation is zero. The model's feet are points; the foot bones carry
//! a short visual toe so tools do not get zero-length bones.

use crate::dynamics::Side;
use crate::eval::{steps, trajectory, Frame, Settings, REPLAY_SECONDS};
use crate::genome::Genome;
use crate::sim::{Exclusion, Landing};
use std::fmt::Write;

/// Centimetres per metre.
const CM: f64 = 100.0;
/// Half the distance between the hip joints (m): the planar model has none; a skeleton needs it.
pub const HIP_HALF_WIDTH: f64 = 0.09;
/// The visual toe of the foot bones (m).
pub const TOE: f64 = 0.12;

/// How much motion to export.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Length {
    /// From the start of the walk, this many seconds.
    Seconds(f64),
    /// This many walk cycles (two steps each), from a left heel strike after the gait has
    /// settled (2 s) to the left heel strike that ends the last cycle: a loopable clip.
    Cycles(u32),
}

/// The frames that an export of `length` covers (the BVH's, and the page's glTF and CSV in
/// cycles mode).
pub fn clip(genome: &Genome, settings: &Settings, fps: u32, length: Length) -> Result<Vec<Frame>, String> {
    let mut s = settings.clone();
    match length {
        Length::Seconds(t) => {
            if !(t > 0.0 && t <= 600.0) {
                return Err(format!("length {t} s is outside 0-600 s"));
            }
            s.seconds = t;
            let (frames, _) = trajectory(genome, &s, fps)?;
            Ok(frames)
        }
        Length::Cycles(n) => {
            if n == 0 || n > 100 {
                return Err(format!("{n} walk cycles is outside 1-100"));
            }
            // Enough time for settling plus the cycles at a slow cadence.
            s.seconds = 2.0 + 3.0 * n as f64 + 4.0;
            let (frames, outcome) = trajectory(genome, &s, fps)?;
            // Left heel strikes: the kernel's left steps (not stance changes, which include
            // replants), each at the first frame at or after it on the left foot (a replant
            // may hand the stance back to the right foot for a frame).
            let (landings, _) = steps(genome, &s);
            let strikes: Vec<usize> = landings
                .iter()
                .filter(|l| l.kind == Landing::Step && l.side == Side::Left && l.time >= 2.0)
                .filter_map(|l| frames.iter().position(|f| f.time >= l.time - 1e-9 && f.stance == Side::Left))
                .collect();
            if strikes.len() < n as usize + 1 {
                let why = if outcome.excluded != Exclusion::None {
                    format!(" (it stops: {})", outcome.excluded.name())
                } else {
                    String::new()
                };
                return Err(format!("this gait does not walk {n} full cycles{why}"));
            }
            Ok(frames[strikes[0]..=strikes[n as usize]].to_vec())
        }
    }
}

/// The BVH text of `genome`'s walk at `fps` frames a second.
pub fn bvh(genome: &Genome, settings: &Settings, fps: u32, length: Length) -> Result<String, String> {
    if ![24, 30, 60, 120].contains(&fps) {
        return Err(format!("frame rate {fps} is not one of 24, 30, 60, 120"));
    }
    let frames = clip(genome, settings, fps, length)?;
    let body = &settings.body;
    let (thigh, shin) = (body.thigh.length * CM, body.shin.length * CM);
    let mut out = String::with_capacity(64 * frames.len() + 2048);
    out.push_str("HIERARCHY\nROOT Hips\n{\n\tOFFSET 0.0000 0.0000 0.0000\n");
    out.push_str("\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
    for (name, side) in [("Left", 1.0), ("Right", -1.0)] {
        let _ = write!(
            out,
            "\tJOINT {name}UpLeg\n\t{{\n\t\tOFFSET {:.4} 0.0000 0.0000\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\
             \t\tJOINT {name}Leg\n\t\t{{\n\t\t\tOFFSET 0.0000 {:.4} 0.0000\n\t\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\
             \t\t\tJOINT {name}Foot\n\t\t\t{{\n\t\t\t\tOFFSET 0.0000 {:.4} 0.0000\n\t\t\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\
             \t\t\t\tEnd Site\n\t\t\t\t{{\n\t\t\t\t\tOFFSET 0.0000 0.0000 {:.4}\n\t\t\t\t}}\n\t\t\t}}\n\t\t}}\n\t}}\n",
            side * HIP_HALF_WIDTH * CM,
            -thigh,
            -shin,
            TOE * CM
        );
    }
    out.push_str("}\nMOTION\n");
    let _ = writeln!(out, "Frames: {}", frames.len());
    let _ = writeln!(out, "Frame Time: {:.8}", 1.0 / fps as f64);
    let z0 = frames.first().map_or(0.0, |f| f.pose.hip[0]);
    for f in &frames {
        let [hip_l, knee_l, hip_r, knee_r] = f.angles.map(f64::to_degrees);
        let _ = writeln!(
            out,
            "0.0000 {:.4} {:.4} 0.0000 0.0000 0.0000 0.0000 {:.4} 0.0000 0.0000 {:.4} 0.0000 0.0000 0.0000 0.0000 \
             0.0000 {:.4} 0.0000 0.0000 {:.4} 0.0000 0.0000 0.0000 0.0000",
            f.pose.hip[1] * CM,
            (f.pose.hip[0] - z0) * CM,
            -hip_l,
            knee_l,
            -hip_r,
            knee_r
        );
    }
    Ok(out)
}

/// A stick-figure strip of one stride, as the paper's figure 4 draws its walking patterns: the
/// walker (side view, walking right) at `figures` moments evenly spaced over one walk cycle
/// (left heel strike to left heel strike, after 2 s), side by side as in a filmstrip (each
/// figure about its own hip, so the poses do not overlap), as SVG. Left leg blue, right leg orange; the pelvis and the upper body the model carries as a
/// short upright torso (it is a point mass held upright: drawn, not simulated in shape).
pub fn strip_svg(genome: &Genome, settings: &Settings, figures: usize, title: &str) -> Result<String, String> {
    figure_svg(&[(genome, title)], settings, figures)
}

/// The paper's figure 4 for one step length: of the gallery's walks, the two that move most
/// differently (`archive::most_different`), each as a stick-figure strip of one stride titled
/// with its 20 s replay's measures. The command's `paper --figures` and the page's paper mode.
pub fn paper_figure(gallery: &[(Genome, crate::eval::Outcome)], target: f64) -> Result<String, String> {
    let outcomes: Vec<&crate::eval::Outcome> = gallery.iter().map(|(_, o)| o).collect();
    let chosen = crate::archive::most_different(&outcomes);
    if chosen.is_empty() {
        return Err(format!("no honest walk at {target} m to draw"));
    }
    let settings = Settings::new(target, REPLAY_SECONDS);
    let titles: Vec<String> = chosen
        .iter()
        .enumerate()
        .map(|(n, &k)| {
            let r = crate::trial::replay(&gallery[k].0, target);
            format!(
                "pattern {}: step {:.2} m, {:.0} steps/min, swing knee {:.0}°, knee at strike {:.0}°",
                n + 1,
                r.step_length,
                r.cadence,
                r.gait.swing_knee_peak,
                r.gait.knee_at_strike
            )
        })
        .collect();
    let strips: Vec<(&Genome, &str)> = chosen.iter().zip(&titles).map(|(&k, t)| (&gallery[k].0, t.as_str())).collect();
    figure_svg(&strips, &settings, 9)
}

/// Several strips one above the other (the paper's figure 4: two patterns at one step length).
pub fn figure_svg(strips: &[(&Genome, &str)], settings: &Settings, figures: usize) -> Result<String, String> {
    let mut parts = Vec::new();
    for (g, title) in strips {
        parts.push(strip_parts(g, settings, figures, title)?);
    }
    let width = parts.iter().map(|p| p.0).fold(0.0, f64::max);
    let height: f64 = parts.iter().map(|p| p.1).sum();
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.1} {height:.1}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
    );
    let mut y = 0.0;
    for (_, h, body) in parts {
        let _ = writeln!(svg, "<g transform=\"translate(0 {y:.1})\">\n{body}</g>");
        y += h;
    }
    svg.push_str("</svg>\n");
    Ok(svg)
}

fn strip_parts(
    genome: &Genome,
    settings: &Settings,
    figures: usize,
    title: &str,
) -> Result<(f64, f64, String), String> {
    let frames = clip(genome, settings, 60, Length::Cycles(1))?;
    let figures = figures.clamp(2, 24);
    let picked: Vec<&Frame> = (0..figures).map(|i| &frames[i * (frames.len() - 1) / (figures - 1)]).collect();
    const SCALE: f64 = 200.0; // pixels per metre
    const PAD: f64 = 24.0;
    /// Distance between neighbouring figures' hips (m).
    const SPACING: f64 = 0.62;
    let (body_top, ground) = (1.4, 0.0);
    let width = ((figures - 1) as f64 * SPACING + 1.0) * SCALE + 2.0 * PAD;
    let height = (body_top - ground) * SCALE + 2.0 * PAD + 18.0;
    let mut svg = String::new();
    let _ = write!(
        svg,
        "<text x=\"{PAD}\" y=\"{:.1}\" font-size=\"14\" fill=\"#222\">{}</text>\n\
         <line x1=\"0\" y1=\"{:.1}\" x2=\"{width:.1}\" y2=\"{:.1}\" stroke=\"#999\" stroke-width=\"1.5\"/>\n",
        PAD,
        xml_escape(title),
        PAD + 18.0 + body_top * SCALE,
        PAD + 18.0 + body_top * SCALE
    );
    for (i, f) in picked.iter().enumerate() {
        let p = &f.pose;
        // This figure's place in the strip: its hip at i spacings from the first.
        let hip_at = PAD + 0.5 * SCALE + i as f64 * SPACING * SCALE;
        let px = |x: f64| hip_at + (x - p.hip[0]) * SCALE;
        let py = |y: f64| PAD + 18.0 + (body_top - y) * SCALE;
        let _ = writeln!(svg, "<g stroke-linecap=\"round\" stroke-linejoin=\"round\" fill=\"none\">");
        // Torso (the upper body the pelvis carries, upright) and the pelvis.
        let _ = writeln!(
            svg,
            "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"#444\" stroke-width=\"5\"/>",
            px(p.hip[0]),
            py(p.hip[1]),
            px(p.hip[0]),
            py(p.hip[1] + 0.36)
        );
        for (side, colour) in [(1usize, "#e8823a"), (0usize, "#2f6fd0")] {
            let _ = writeln!(
                svg,
                "<polyline points=\"{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}\" stroke=\"{colour}\" stroke-width=\"4\"/>",
                px(p.hip[0]),
                py(p.hip[1]),
                px(p.knee[side][0]),
                py(p.knee[side][1]),
                px(p.foot[side][0]),
                py(p.foot[side][1])
            );
        }
        let _ = writeln!(svg, "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"5\" fill=\"#444\"/>\n<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"9\" fill=\"#444\"/>\n</g>", px(p.hip[0]), py(p.hip[1]), px(p.hip[0]), py(p.hip[1] + 0.45));
    }
    Ok((width, height, svg))
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The trajectory CSV (`replay --trace`, the page's "trajectory CSV"): a header of
/// `Frame::COLUMNS`, then a row per frame: time and positions in seconds and metres, angles in
/// radians, 6 decimals; stance as L or R.
pub fn trajectory_csv(frames: &[Frame]) -> String {
    let mut csv = Frame::COLUMNS.join(",") + "\n";
    for f in frames {
        let v = f.to_array();
        let _ = write!(csv, "{:.6},{}", v[0], f.stance.letter());
        for x in &v[2..] {
            let _ = write!(csv, ",{x:.6}");
        }
        csv.push('\n');
    }
    csv
}

#[cfg(test)]
mod tests {

    #[test]
    fn a_strip_draws_each_pose_of_one_stride() {
        let g = crate::genome::Genome::from_code(&walking_code()).unwrap();
        let settings = Settings::new(0.5, 20.0);
        let svg = strip_svg(&g, &settings, 9, "a <walk> & more").unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        // Nine figures, each with two legs and a torso; the title escaped.
        assert_eq!(svg.matches("<polyline").count(), 18);
        assert_eq!(svg.matches("stroke=\"#2f6fd0\"").count(), 9, "left legs");
        assert!(svg.contains("a &lt;walk&gt; &amp; more"));
        assert_eq!(svg, strip_svg(&g, &settings, 9, "a <walk> & more").unwrap(), "the same bytes every time");
        let two = figure_svg(&[(&g, "1"), (&g, "2")], &settings, 5).unwrap();
        assert_eq!(two.matches("<polyline").count(), 20);
    }

    /// The committed 0.5 m walk of the paper run (docs/runs).
    fn walking_code() -> String {
        let text =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/runs/paper-small-seed1.json"))
                .unwrap();
        let at = text.find("\"target\": 0.5").unwrap();
        let from = text[..at].rfind("\"code\": \"").unwrap() + 9;
        text[from..from + crate::genome::PAPER_CODE_CHARS].to_string()
    }
    use super::*;
    use crate::rng::SplitMix64;

    /// Forward kinematics of the BVH skeleton (rotations about X only) against the simulated
    /// points, so the signs and units above are what the body does.
    #[test]
    fn the_skeleton_reproduces_the_simulated_knees_and_feet() {
        let g = Genome::random(&mut SplitMix64::new(3));
        let settings = Settings::new(0.5, 1.0);
        let text = bvh(&g, &settings, 60, Length::Seconds(1.0)).unwrap();
        let (frames, _) = trajectory(&g, &settings, 60).unwrap();
        let motion: Vec<Vec<f64>> = text
            .lines()
            .skip_while(|l| !l.starts_with("Frame Time"))
            .skip(1)
            .map(|l| l.split(' ').map(|x| x.parse().unwrap()).collect())
            .collect();
        assert_eq!(motion.len(), frames.len());
        let z0 = frames[0].pose.hip[0];
        for (row, f) in motion.iter().zip(&frames) {
            let hip = [row[2] / CM + z0, row[1] / CM];
            assert!((hip[0] - f.pose.hip[0]).abs() < 1e-5 && (hip[1] - f.pose.hip[1]).abs() < 1e-5);
            for (leg, (up, low)) in [(0, (7, 10)), (1, (16, 19))] {
                // Rotation about +X by a turns the down vector (0,-1,0) to (0,-cos a,-sin a):
                // in (forward z, up y) that is (-sin a, -cos a).
                let a1 = row[up].to_radians();
                let a2 = a1 + row[low].to_radians();
                let knee =
                    [hip[0] - settings.body.thigh.length * a1.sin(), hip[1] - settings.body.thigh.length * a1.cos()];
                let foot =
                    [knee[0] - settings.body.shin.length * a2.sin(), knee[1] - settings.body.shin.length * a2.cos()];
                for (got, want) in [(knee, f.pose.knee[leg]), (foot, f.pose.foot[leg])] {
                    assert!((got[0] - want[0]).abs() < 1e-4 && (got[1] - want[1]).abs() < 1e-4, "{got:?} vs {want:?}");
                }
            }
        }
    }

    #[test]
    fn bad_export_settings_are_errors() {
        let g = Genome::random(&mut SplitMix64::new(3));
        let s = Settings::new(0.5, 1.0);
        assert!(bvh(&g, &s, 50, Length::Seconds(1.0)).unwrap_err().contains("frame rate"));
        assert!(bvh(&g, &s, 60, Length::Seconds(-1.0)).is_err());
        // A random net falls long before it walks a cycle.
        assert!(bvh(&g, &s, 60, Length::Cycles(2)).unwrap_err().contains("does not walk"));
    }
}
