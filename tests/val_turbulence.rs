//! Continuous turbulence: the frequency-domain RMS (exact transfer functions, Dryden PSD)
//! against a long time-domain Dryden run (independent: a discretized shaping filter driven by
//! seeded white noise, integrated by dopri5).

use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn val_dryden_psd_rms_matches_a_long_time_domain_run() {
    let sc = flexfly::scenario::load(&root().join("scenarios/dryden.toml"), &["simulation.duration=600".into()]).unwrap();
    let model = flexfly::model::Model::from_scenario(&sc);
    let mm = flexfly::model::paper::to_matrix_model(&model, sc.units, &sc.name);
    let v = model.speed_of(&sc.flight);
    let psd = flexfly::analysis::turbulence::analyze(&mm, sc.flight.density, v, flexfly::analysis::turbulence::Spectrum::Dryden, 5.0, 1750.0, 4000).unwrap();
    struct Sums(Vec<[f64; 2]>, usize);
    impl flexfly::simulate::Observer for Sums {
        fn chunk(&mut self, samples: &[flexfly::simulate::Sample]) -> Result<(), flexfly::error::Error> {
            for s in samples {
                // Past the first 20 s (the start from rest).
                if s.t_s >= 20.0 {
                    for (acc, v) in self.0.iter_mut().zip(&s.values) {
                        acc[0] += v;
                        acc[1] += v * v;
                    }
                    self.1 += 1;
                }
            }
            Ok(())
        }
    }
    let mut sums = Sums(vec![[0.0; 2]; 9], 0);
    flexfly::simulate::run(&sc, &mut [&mut sums], &mut |_| {}).unwrap();
    let n = sums.1 as f64;
    use flexfly::simulate::Channel;
    for (channel, name) in [(Channel::Pitch, "pitch"), (Channel::TipDeflection, "tip_deflection"), (Channel::PitchRate, "pitch_rate"), (Channel::LoadFactor, "load_factor")] {
        let [s1, s2] = sums.0[channel as usize];
        let rms_time = (s2 / n - (s1 / n).powi(2)).sqrt();
        let o = psd.outputs.iter().find(|o| o.name == name).unwrap();
        let rms_psd = o.rms.unwrap();
        eprintln!("{name}: time {rms_time:.5}, PSD {rms_psd:.5} ({:+.2}%)", 100.0 * (rms_time - rms_psd) / rms_psd);
        // 580 s is ~1000 correlation times of these outputs: the RMS estimate scatters ~2%.
        assert!((rms_time - rms_psd).abs() < 0.05 * rms_psd, "{name}: {rms_time} vs {rms_psd}");
    }
    assert!(psd.outputs.iter().find(|o| o.name == "plunge").unwrap().rms.is_none(), "plunge drifts");
}
