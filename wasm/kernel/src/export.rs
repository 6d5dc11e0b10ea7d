//! Motion export for animation tools: BVH, the motion-capture format Blender, Maya and game
//! engines import. Written here, in the kernel, so the page and the command give the same
//! bytes for the same gait.
//!
//! BVH has no comments, so the conventions are stated here and in the README: Y up, the walk goes along +Z, X is the body's left; units are centimetres (what
//! most tools expect of BVH); rotations in degrees. The gait is planar, so every joint turns
//! about the body's lateral axis X: hip flexion (thigh forward) is a negative X rotation,
//! knee flexion a positive one, as the right-hand rule about +X gives. The pelvis never tilts
//! [3.1], so the root's rotation is zero. The foot joint turns with the ankle: dorsiflexion
//! (the toe up) is a negative X rotation. A body with feet gives the foot bone its own toe
//! (the End Site, where the simulated toe is); the paper's feet are points, and their foot
//! bones carry a short visual toe so tools do not get zero-length bones.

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
    Ok(bvh_of(&frames, &settings.body, fps))
}

/// The foot bone's rest offset from the ankle, [up, forward] (m): where the toe is with the
/// ankle square and the shin upright, read from the first frame (the foot is rigid); the
/// visual `TOE` where the foot is a point.
pub fn foot_offset(frames: &[Frame]) -> [f64; 2] {
    let Some(f) = frames.first() else { return [0.0, TOE] };
    let p = &f.pose;
    let (up, forward) = (p.toe[0][1] - p.foot[0][1], p.toe[0][0] - p.foot[0][0]);
    if libm::hypot(up, forward) < 1e-9 {
        return [0.0, TOE];
    }
    // The foot's turn from rest about +X: the thigh's, the knee's and the ankle's (a positive
    // X rotation takes forward towards down).
    let turn = -f.angles[0] + f.angles[1] - f.ankles[0];
    let (s, c) = libm::sincos(-turn);
    [up * c - forward * s, up * s + forward * c]
}

/// The BVH text of these frames of a walker with this body's legs.
pub fn bvh_of(frames: &[Frame], body: &crate::body::Body, fps: u32) -> String {
    let (thigh, shin) = (body.thigh.length * CM, body.shin.length * CM);
    let [foot_up, foot_forward] = foot_offset(frames).map(|x| x * CM);
    let mut out = String::with_capacity(80 * frames.len() + 2048);
    out.push_str("HIERARCHY\nROOT Hips\n{\n\tOFFSET 0.0000 0.0000 0.0000\n");
    out.push_str("\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
    for (name, side) in [("Left", 1.0), ("Right", -1.0)] {
        let _ = write!(
            out,
            "\tJOINT {name}UpLeg\n\t{{\n\t\tOFFSET {:.4} 0.0000 0.0000\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\
             \t\tJOINT {name}Leg\n\t\t{{\n\t\t\tOFFSET 0.0000 {:.4} 0.0000\n\t\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\
             \t\t\tJOINT {name}Foot\n\t\t\t{{\n\t\t\t\tOFFSET 0.0000 {:.4} 0.0000\n\t\t\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\
             \t\t\t\tEnd Site\n\t\t\t\t{{\n\t\t\t\t\tOFFSET 0.0000 {:.4} {:.4}\n\t\t\t\t}}\n\t\t\t}}\n\t\t}}\n\t}}\n",
            side * HIP_HALF_WIDTH * CM,
            -thigh,
            -shin,
            foot_up,
            foot_forward
        );
    }
    out.push_str("}\nMOTION\n");
    let _ = writeln!(out, "Frames: {}", frames.len());
    let _ = writeln!(out, "Frame Time: {:.8}", 1.0 / fps as f64);
    let z0 = frames.first().map_or(0.0, |f| f.pose.hip[0]);
    for f in frames {
        let [hip_l, knee_l, hip_r, knee_r] = f.angles.map(f64::to_degrees);
        let [ankle_l, ankle_r] = f.ankles.map(f64::to_degrees);
        // A zero rotation is written as 0.0000, never -0.0000 (the paper's ankles never turn).
        let foot = |a: f64| if a == 0.0 { 0.0 } else { -a };
        let _ = writeln!(
            out,
            "0.0000 {:.4} {:.4} 0.0000 0.0000 0.0000 0.0000 {:.4} 0.0000 0.0000 {:.4} 0.0000 0.0000 {:.4} 0.0000 \
             0.0000 {:.4} 0.0000 0.0000 {:.4} 0.0000 0.0000 {:.4} 0.0000",
            f.pose.hip[1] * CM,
            (f.pose.hip[0] - z0) * CM,
            -hip_l,
            knee_l,
            foot(ankle_l),
            -hip_r,
            knee_r,
            foot(ankle_r)
        );
    }
    out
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
    Ok(strip_of(&frames, figures, title))
}

/// A strip of `figures` poses evenly spaced over these frames: (width, height, SVG body).
fn strip_of(frames: &[Frame], figures: usize, title: &str) -> (f64, f64, String) {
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
        // Each leg hip, knee, ankle, and its foot from the ankle to the heel, along the sole to
        // the toe and back to the ankle (on the paper's point feet all at the ankle).
        for (side, colour) in [(1usize, "#e8823a"), (0usize, "#2f6fd0")] {
            let points = [p.hip, p.knee[side], p.foot[side], p.heel[side], p.toe[side], p.foot[side]];
            let points: Vec<String> = points.iter().map(|q| format!("{:.1},{:.1}", px(q[0]), py(q[1]))).collect();
            let _ = writeln!(svg, "<polyline points=\"{}\" stroke=\"{colour}\" stroke-width=\"4\"/>", points.join(" "));
        }
        let _ = writeln!(svg, "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"5\" fill=\"#444\"/>\n<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"9\" fill=\"#444\"/>\n</g>", px(p.hip[0]), py(p.hip[1]), px(p.hip[0]), py(p.hip[1] + 0.45));
    }
    (width, height, svg)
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

    /// Frames of a walker with feet (a heel 5 cm behind the ankle, a toe 18 cm ahead, the sole
    /// 7 cm below it), its hip, knee and ankle turning, from the joints' angles alone.
    fn footed_frames() -> Vec<Frame> {
        let body = crate::body::Body::default();
        let (thigh, shin) = (body.thigh.length, body.shin.length);
        let ccw = |v: [f64; 2], a: f64| [v[0] * a.cos() - v[1] * a.sin(), v[0] * a.sin() + v[1] * a.cos()];
        let add = |a: [f64; 2], b: [f64; 2]| [a[0] + b[0], a[1] + b[1]];
        (0..40)
            .map(|i| {
                let t = i as f64 / 40.0;
                let mut pose = Pose { hip: [0.8 * t, 0.82], ..Pose::default() };
                let mut angles = [0.0; 4];
                let mut ankles = [0.0; 2];
                for leg in 0..2 {
                    let phase = 2.0 * core::f64::consts::PI * (t + 0.5 * leg as f64);
                    let (hip, knee, ankle) = (0.4 * phase.sin(), 0.5 + 0.4 * phase.cos(), 0.3 * (2.0 * phase).sin());
                    pose.knee[leg] = add(pose.hip, ccw([0.0, -thigh], hip));
                    pose.foot[leg] = add(pose.knee[leg], ccw([0.0, -shin], hip - knee));
                    pose.heel[leg] = add(pose.foot[leg], ccw([-0.05, -0.07], hip - knee + ankle));
                    pose.toe[leg] = add(pose.foot[leg], ccw([0.18, -0.07], hip - knee + ankle));
                    angles[2 * leg] = hip;
                    angles[2 * leg + 1] = knee;
                    ankles[leg] = ankle;
                }
                Frame { time: t, stance: Side::Left, pose, angles, ankles }
            })
            .collect()
    }

    #[test]
    fn a_strip_draws_the_foot_from_heel_to_toe() {
        let frames = footed_frames();
        let (_, _, svg) = strip_of(&frames, 2, "feet");
        // The first figure's left leg: hip, knee, ankle, heel, toe, back to the ankle, drawn
        // about its hip (at 24 + 100 px, 200 px a metre, 18 px under the title).
        let f = &frames[0];
        let px =
            |q: [f64; 2]| format!("{:.1},{:.1}", 124.0 + (q[0] - f.pose.hip[0]) * 200.0, 42.0 + (1.4 - q[1]) * 200.0);
        let p = &f.pose;
        let left = [p.hip, p.knee[0], p.foot[0], p.heel[0], p.toe[0], p.foot[0]].map(px).join(" ");
        assert!(svg.contains(&format!("<polyline points=\"{left}\" stroke=\"#2f6fd0\"")), "{left}\n{svg}");
    }

    /// The BVH foot joint turns with the ankle: its End Site, carried through the hip, knee and
    /// ankle rotations written for each frame, lands on the simulated toe.
    #[test]
    fn the_foot_bone_turns_with_the_ankle_to_the_toe() {
        let frames = footed_frames();
        let body = crate::body::Body::default();
        let text = bvh_of(&frames, &body, 60);
        let site: Vec<f64> = text
            .lines()
            .skip_while(|l| !l.contains("End Site"))
            .nth(2)
            .unwrap()
            .split_whitespace()
            .skip(1)
            .map(|x| x.parse().unwrap())
            .collect();
        assert!((site[1] + 7.0).abs() < 1e-3 && (site[2] - 18.0).abs() < 1e-3, "{site:?}");
        let motion: Vec<Vec<f64>> = text
            .lines()
            .skip_while(|l| !l.starts_with("Frame Time"))
            .skip(1)
            .map(|l| l.split(' ').map(|x| x.parse().unwrap()).collect())
            .collect();
        let z0 = frames[0].pose.hip[0];
        // A rotation by a about +X takes (up, forward) to (up cos a - forward sin a, up sin a +
        // forward cos a).
        let rot = |[y, z]: [f64; 2], a: f64| [y * a.cos() - z * a.sin(), y * a.sin() + z * a.cos()];
        for (row, f) in motion.iter().zip(&frames) {
            for (leg, (up, low, foot)) in [(0, (7, 10, 13)), (1, (16, 19, 22))] {
                let a1 = row[up].to_radians();
                let a2 = a1 + row[low].to_radians();
                let a3 = a2 + row[foot].to_radians();
                let hip = [row[1] / CM, row[2] / CM + z0];
                let knee = rot([-body.thigh.length, 0.0], a1);
                let ankle = rot([-body.shin.length, 0.0], a2);
                let toe = rot([site[1] / CM, site[2] / CM], a3);
                let got = [hip[1] + knee[1] + ankle[1] + toe[1], hip[0] + knee[0] + ankle[0] + toe[0]];
                let want = f.pose.toe[leg];
                assert!((got[0] - want[0]).abs() < 1e-4 && (got[1] - want[1]).abs() < 1e-4, "{got:?} vs {want:?}");
            }
        }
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
    use crate::dynamics::Pose;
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
