use super::*;

fn stiff_command(eq: f64, stiffness: f64) -> Command {
    Command::EqStiffness { eq, stiffness }
}

#[test]
fn symmetric_springs_follow_the_closed_form() {
    // Motors at e ± p: τ = −2 k cosh(a p) sinh(a (q − e)) while both stay off their stops.
    let s = Springs::qbmove();
    let (e, p) = (0.1, 0.5);
    for q in [-0.2, 0.05, 0.1, 0.3] {
        let closed = -2.0 * s.k[0] * (s.a[0] * p).cosh() * (s.a[0] * (q - e)).sinh();
        let model = s.shaft_torque(q, &[e + p, e - p]);
        // Two sinh of arguments ≤ 8 summed: rounding at ~1e-16 of 1.5e3 k.
        assert!(
            (model - closed).abs() < 1e-12,
            "q = {q}: {model} vs {closed}"
        );
    }
}

#[test]
fn stiffness_is_the_derivative_of_the_torque() {
    let s = Springs::qbmove();
    let theta = [0.45, -0.3];
    for q in [-0.2, 0.0, 0.1, 0.3] {
        let h = 1e-5;
        let numeric = -(s.shaft_torque(q + h, &theta) - s.shaft_torque(q - h, &theta)) / (2.0 * h);
        // Central difference: error (h² / 6) τ''' ≈ 1.7e-11 · a³ · σ ≈ 1e-8 relative.
        let exact = s.stiffness(q, &theta);
        assert!(
            (numeric - exact).abs() < 1e-6 * exact,
            "q = {q}: {numeric} vs {exact}"
        );
    }
    // Past the stop an element adds nothing.
    assert_eq!(s.stiffness(1.0, &[0.0, 1.0]), s.a[1] * s.k[1]);
}

#[test]
fn preset_inverts_stiffness_and_matches_acosh() {
    let p = QbmoveParams::qbmove();
    let (lo, hi) = p.stiffness_range();
    // 2 a k = 0.0342 N m/rad (preset 0) to 9.3 N m/rad (preset 0.7).
    assert!((lo - 2.0 * 8.9992 * 0.0019).abs() < 1e-15);
    assert!(hi > 9.0 && hi < 9.5, "{hi}");
    let s = p.springs;
    for target in [0.5, 2.0, 8.0, 9.0] {
        let preset = s.preset_for_stiffness(target, p.preset_max).unwrap();
        let closed = (target / (2.0 * s.a[0] * s.k[0])).acosh() / s.a[0];
        assert!((preset - closed).abs() < 1e-12, "{preset} vs {closed}");
        assert!((s.stiffness_at_preset(preset) - target).abs() < 1e-9 * target);
    }
    assert!(s.preset_for_stiffness(hi * 1.01, p.preset_max).is_none());
    assert!(s.preset_for_stiffness(lo * 0.99, p.preset_max).is_none());
}

#[test]
fn bad_commands_name_their_input() {
    let p = QbmoveParams::qbmove();
    let cases = [
        (
            Command::EqPreset {
                eq: 0.0,
                preset: -0.1,
            },
            "preset",
        ),
        (
            Command::EqPreset {
                eq: 0.0,
                preset: 0.75,
            },
            "preset",
        ),
        (stiff_command(0.0, 20.0), "stiffness_ref"),
        (stiff_command(0.0, 0.0), "stiffness_ref"),
        (stiff_command(f64::NAN, 1.0), "theta_eq"),
        (Command::Motors([4.0, 0.0]), "motor_ref_1"),
        (
            Command::EqPreset {
                eq: 3.0,
                preset: 0.5,
            },
            "motor_ref_1",
        ),
        (
            Command::EqPreset {
                eq: -3.0,
                preset: 0.5,
            },
            "motor_ref_2",
        ),
    ];
    for (command, name) in cases {
        let err = command.motor_refs(&p).unwrap_err();
        assert!(err.starts_with(name), "{command:?}: {err}");
    }
    let ok = Command::EqPreset {
        eq: 0.2,
        preset: 0.3,
    }
    .motor_refs(&p)
    .unwrap();
    assert_eq!(ok, [0.5, 0.2 - 0.3]);
}

#[test]
fn holds_a_static_deflection_with_the_motors_backed_off_by_tau_over_kp() {
    // Shaft clamped at e + δ: at rest each motor sits where its PD torque kp (r − θ) balances
    // its spring's reaction; the shaft torque is then the spring torque at those angles.
    let p = QbmoveParams::qbmove();
    let cmd = stiff_command(0.0, 8.0);
    let delta = 0.05;
    let mut dev = Qbmove::new(p, cmd, delta, 0.0).unwrap();
    for k in 0..2000 {
        dev.step(k as f64 * 1e-3, 1e-3, cmd, delta, 0.0).unwrap();
    }
    let (theta, omega) = dev.motors();
    let spring = p.springs.torques(delta, &theta);
    let refs = dev.refs();
    for i in 0..2 {
        // Settled: the loop's time constant is ~10 ms, 2 s is 200 of them.
        assert!(omega[i].abs() < 1e-9, "{omega:?}");
        let residual = p.kp * (refs[i] - theta[i]) - p.bm * omega[i] - spring[i];
        assert!(residual.abs() < 1e-9, "motor {i}: {residual}");
    }
    // Small deflection: τ ≈ −σ δ with σ the series stiffness of spring and PD loop,
    // 8 against 2 · 250: τ within (1 − 8/500 · ½) ≈ 1 % of −8 δ, plus the sinh hardening
    // (a δ)² / 6 ≈ 3.4 %.
    let tau = dev.torque(delta);
    assert!(tau < -0.38 && tau > -0.43, "{tau}");
}

#[test]
fn small_deflection_stiffness_is_the_commanded_one() {
    let p = QbmoveParams::qbmove();
    for target in [1.0, 4.0, 8.0] {
        let cmd = stiff_command(0.3, target);
        let dev = Qbmove::new(p, cmd, 0.3, 0.0).unwrap();
        assert!((dev.stiffness(0.3) - target).abs() < 1e-9 * target);
        assert!(dev.torque(0.3).abs() < 1e-12);
    }
}

#[test]
fn samples_at_500_hz_only() {
    let p = QbmoveParams::qbmove();
    let cmd = Command::EqPreset {
        eq: 0.0,
        preset: 0.4,
    };
    let mut dev = Qbmove::new(p, cmd, 0.0, 0.0).unwrap();
    let moving = Command::EqPreset {
        eq: 0.5,
        preset: 0.4,
    };
    let mut changes = Vec::new();
    let mut last = dev.measured();
    for k in 0..20 {
        let t = k as f64 * 0.5e-3;
        dev.step(t, 0.5e-3, moving, 0.1 * t, 0.1).unwrap();
        if dev.measured() != last {
            changes.push(k + 1);
            last = dev.measured();
        }
    }
    // Every 4th half-millisecond: 2 ms, 4 ms, …
    assert_eq!(changes, vec![4, 8, 12, 16, 20]);
    // The shaft sample is the extrapolated angle at the instant: 0.1 · 0.01 s.
    assert!((dev.measured()[2] - 0.001).abs() < 1e-15);
}

#[test]
fn tracks_an_equilibrium_step_within_the_loop_time() {
    let p = QbmoveParams::qbmove();
    let mut dev = Qbmove::new(p, stiff_command(0.0, 8.0), 0.0, 0.0).unwrap();
    // 0.02 rad: kp · 0.02 = 5 N m stays under the 6 N m limit, so the loop is linear.
    let cmd = stiff_command(0.02, 8.0);
    for k in 0..100 {
        dev.step(k as f64 * 1e-3, 1e-3, cmd, 0.02, 0.0).unwrap();
    }
    // Critically damped at 104 rad/s: after 0.1 s (10 time constants) the error is
    // (1 + ωt) e^(−ωt) ≈ 3.5e-4 of the 0.02 rad step, 7e-6 rad, from the static balance
    // kp (r − θ) = spring reaction (the pretension k sinh(a p) ≈ 0.45 N m backs each motor
    // off by 1.8 mrad): its residual is then under kp · 1.2e-5 = 0.003 N m.
    let (theta, _) = dev.motors();
    let refs = dev.refs();
    let spring = p.springs.torques(0.02, &theta);
    for i in 0..2 {
        let residual = p.kp * (refs[i] - theta[i]) - spring[i];
        assert!(residual.abs() < 0.003, "motor {i}: {residual}");
    }
}

#[test]
fn default_position_loop_is_critically_damped() {
    let p = QbmoveParams::qbmove();
    let zeta = p.kd / (2.0 * (p.kp * p.jm).sqrt());
    // KD_QB is 2 √(kp J) rounded to four digits: ζ within 1e-4 of 1.
    assert!((zeta - 1.0).abs() < 1e-4, "{zeta}");
}

/// A device holding its equilibrium, the shaft moving slowly, stepped one encoder period at
/// a time, so that each step ends on a sample instant; returns every sample's noise, that
/// is the measurement minus the truth at its instant, channel by channel.
fn encoder_noise(noise: EncoderNoise, samples: usize) -> Vec<[f64; 6]> {
    let p = QbmoveParams::qbmove();
    let cmd = stiff_command(0.0, 8.0);
    let h = 1.0 / p.rate_meas;
    let mut dev = Qbmove::with_encoders(p, noise, cmd, (0.0, 0.05), 0.0).unwrap();
    let mut out = Vec::with_capacity(samples);
    for k in 0..samples {
        let t = k as f64 * h;
        let (q, q_dot) = (0.05 * t, 0.05);
        dev.step(t, h, cmd, q, q_dot).unwrap();
        let (theta, omega) = dev.motors();
        let truth = [theta[0], theta[1], q + q_dot * h, omega[0], omega[1], q_dot];
        let m = dev.measured();
        out.push([0, 1, 2, 3, 4, 5].map(|i| m[i] - truth[i]));
    }
    out
}

#[test]
fn encoder_noise_has_table_two_statistics() {
    const N: usize = 20_000;
    let noise = EncoderNoise::table_two(true, 42);
    // Table II: 3σ = 0.001 rad on the angles, 0.002 rad/s on the rates.
    assert_eq!(noise.sigma_angle, 0.001 / 3.0);
    assert_eq!(noise.sigma_rate, 0.002 / 3.0);
    let draws = encoder_noise(noise, N);
    for ch in 0..6 {
        let sigma = if ch < 3 {
            noise.sigma_angle
        } else {
            noise.sigma_rate
        };
        let x: Vec<f64> = draws.iter().map(|d| d[ch]).collect();
        let mean = x.iter().sum::<f64>() / N as f64;
        let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (N - 1) as f64).sqrt();
        let beyond = x.iter().filter(|v| v.abs() > 3.0 * sigma).count();
        eprintln!(
            "channel {ch}: mean/sigma {:.4}, sd/sigma {:.4}, beyond 3 sigma {beyond}",
            mean / sigma,
            sd / sigma
        );
        // The mean of N draws has σ/√N: 4.5 of those is exceeded with probability 7e-6.
        assert!(
            mean.abs() < 4.5 * sigma / (N as f64).sqrt(),
            "channel {ch}: mean {mean} for sigma {sigma}"
        );
        // The sample deviation's relative spread is 1/√(2N) = 0.5 %: 3 % is six of those.
        assert!(
            (sd / sigma - 1.0).abs() < 0.03,
            "channel {ch}: sd {sd} for sigma {sigma}"
        );
        // Gaussian tails: 0.27 % beyond 3σ, 54 of 20 000 with a binomial spread of 7.3;
        // 54 ± 30 is four of those.
        assert!(
            (24..=84).contains(&beyond),
            "channel {ch}: {beyond} draws beyond 3 sigma"
        );
    }
    // Channels are drawn independently: the correlation of neighbours' draws has spread
    // 1/√N = 0.007; 0.035 is five of those.
    for ch in 0..5 {
        let r: f64 = draws.iter().map(|d| d[ch] * d[ch + 1]).sum::<f64>()
            / (N as f64
                * draws.iter().map(|d| d[ch] * d[ch]).sum::<f64>().sqrt()
                * draws
                    .iter()
                    .map(|d| d[ch + 1] * d[ch + 1])
                    .sum::<f64>()
                    .sqrt()
                / N as f64);
        assert!(
            r.abs() < 0.035,
            "channels {ch}, {}: correlation {r}",
            ch + 1
        );
    }
}

#[test]
fn encoder_noise_is_the_seeds() {
    let run = |seed| encoder_noise(EncoderNoise::table_two(true, seed), 200);
    assert_eq!(run(7), run(7));
    let (a, b) = (run(7), run(8));
    // Every draw of another seed differs (equal f64 draws have probability ~0).
    assert!(
        a.iter()
            .zip(&b)
            .all(|(x, y)| x.iter().zip(y).all(|(u, v)| u != v))
    );
}

#[test]
fn noise_off_is_the_truth_and_the_noise_leaves_the_dynamics_alone() {
    let p = QbmoveParams::qbmove();
    let cmd = stiff_command(0.1, 6.0);
    let h = 0.7e-3; // not a divisor of the encoder period: samples fall inside steps.
    let mut plain = Qbmove::new(p, cmd, 0.0, 0.0).unwrap();
    let mut off =
        Qbmove::with_encoders(p, EncoderNoise::table_two(false, 9), cmd, (0.0, 0.0), 0.0).unwrap();
    let mut on =
        Qbmove::with_encoders(p, EncoderNoise::table_two(true, 9), cmd, (0.0, 0.0), 0.0).unwrap();
    for k in 0..500 {
        let t = k as f64 * h;
        let (q, q_dot) = (0.2 * (10.0 * t).sin(), 2.0 * (10.0 * t).cos());
        for dev in [&mut plain, &mut off, &mut on] {
            dev.step(t, h, cmd, q, q_dot).unwrap();
        }
        // Off: the seed is never read; the encoders and the motors are the noiseless
        // device's, bit for bit.
        assert_eq!(off.motors(), plain.motors());
        assert_eq!(off.measured(), plain.measured());
        // On: the same motors bit for bit (the noise is on the measurement only).
        assert_eq!(on.motors(), plain.motors());
        assert_ne!(on.measured(), plain.measured());
    }
}
