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

use crate::eval::{trajectory, Frame, Settings};
use crate::genome::Genome;
use crate::sim::Exclusion;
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
            // Left heel strikes: frames where the stance turns to left.
            let strikes: Vec<usize> = (1..frames.len())
                .filter(|&i| {
                    frames[i].time >= 2.0 && frames[i].stance != frames[i - 1].stance && frames[i].stance as u32 == 0
                })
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
