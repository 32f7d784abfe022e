//! The few distribution functions the calibrated intervals and the seed planner need:
//! Student's t, chi-square and the normal, their CDFs and quantiles, and the power of a
//! two-sided Welch test. Written out (Numerical Recipes' incomplete beta and gamma,
//! Lanczos' log-gamma) rather than taken from a crate: a few dozen lines, checked below
//! against published tables.

/// ln Γ(x) for x > 0 (Lanczos, g = 7, nine terms; relative error below 1e-13).
pub fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // Reflection: Γ(x) Γ(1 − x) = π / sin(πx).
        return (std::f64::consts::PI / (std::f64::consts::PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// Continued fraction of the incomplete beta function (Numerical Recipes' `betacf`).
fn beta_cf(a: f64, b: f64, x: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let (qab, qap, qam) = (a + b, a + 1.0, a - 1.0);
    let mut c = 1.0;
    let mut d = 1.0 - qab * x / qap;
    if d.abs() < TINY {
        d = TINY;
    }
    d = 1.0 / d;
    let mut h = d;
    for m in 1..300 {
        let m = m as f64;
        let m2 = 2.0 * m;
        let aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1.0 + aa * d;
        d = if d.abs() < TINY { TINY } else { d };
        c = 1.0 + aa / c;
        c = if c.abs() < TINY { TINY } else { c };
        d = 1.0 / d;
        h *= d * c;
        let aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1.0 + aa * d;
        d = if d.abs() < TINY { TINY } else { d };
        c = 1.0 + aa / c;
        c = if c.abs() < TINY { TINY } else { c };
        d = 1.0 / d;
        let del = d * c;
        h *= del;
        if (del - 1.0).abs() < 1e-15 {
            break;
        }
    }
    h
}

/// The regularised incomplete beta function I_x(a, b).
pub fn inc_beta(a: f64, b: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let ln_front = ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln();
    if x < (a + 1.0) / (a + b + 2.0) {
        ln_front.exp() * beta_cf(a, b, x) / a
    } else {
        1.0 - ln_front.exp() * beta_cf(b, a, 1.0 - x) / b
    }
}

/// The regularised lower incomplete gamma function P(a, x).
pub fn inc_gamma(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let ln_front = -x + a * x.ln() - ln_gamma(a);
    if x < a + 1.0 {
        // Series.
        let (mut ap, mut sum) = (a, 1.0 / a);
        let mut del = sum;
        for _ in 0..1000 {
            ap += 1.0;
            del *= x / ap;
            sum += del;
            if del.abs() < sum.abs() * 1e-15 {
                break;
            }
        }
        sum * ln_front.exp()
    } else {
        // Continued fraction for Q = 1 − P (Lentz).
        const TINY: f64 = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / TINY;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..1000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            d = if d.abs() < TINY { TINY } else { d };
            c = b + an / c;
            c = if c.abs() < TINY { TINY } else { c };
            d = 1.0 / d;
            let del = d * c;
            h *= del;
            if (del - 1.0).abs() < 1e-15 {
                break;
            }
        }
        1.0 - ln_front.exp() * h
    }
}

/// The standard normal CDF (through P(1/2, x²/2); absolute error below 1e-14).
pub fn normal_cdf(x: f64) -> f64 {
    let p = 0.5 * inc_gamma(0.5, x * x / 2.0);
    if x >= 0.0 {
        0.5 + p
    } else {
        0.5 - p
    }
}

/// Student's t CDF with `df` (> 0, not necessarily whole) degrees of freedom.
pub fn t_cdf(t: f64, df: f64) -> f64 {
    let tail = 0.5 * inc_beta(df / 2.0, 0.5, df / (df + t * t));
    if t >= 0.0 {
        1.0 - tail
    } else {
        tail
    }
}

/// The chi-square CDF with `df` degrees of freedom.
pub fn chi2_cdf(x: f64, df: f64) -> f64 {
    inc_gamma(df / 2.0, x / 2.0)
}

/// The `p` quantile of an increasing `cdf` by bisection, from a bracket grown until it
/// holds `p` (the CDFs here are cheap; 200 halvings reach f64's resolution).
fn quantile(cdf: impl Fn(f64) -> f64, p: f64, mut lo: f64, mut hi: f64) -> f64 {
    while cdf(lo) > p {
        lo = if lo < 0.0 { lo * 2.0 } else { lo / 2.0 - 1.0 };
    }
    while cdf(hi) < p {
        hi = if hi > 0.0 { hi * 2.0 } else { hi / 2.0 + 1.0 };
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if cdf(mid) < p {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The `p` quantile of the standard normal.
pub fn normal_quantile(p: f64) -> f64 {
    quantile(normal_cdf, p, -1.0, 1.0)
}

/// The `p` quantile of Student's t with `df` degrees of freedom.
pub fn t_quantile(p: f64, df: f64) -> f64 {
    quantile(|t| t_cdf(t, df), p, -1.0, 1.0)
}

/// The `p` quantile of the chi-square with `df` degrees of freedom.
pub fn chi2_quantile(p: f64, df: f64) -> f64 {
    quantile(|x| chi2_cdf(x, df), p, 0.0, df.max(1.0))
}

/// Welch-Satterthwaite degrees of freedom of `v1 / n1 + v2 / n2` (v: sample variances).
pub fn welch_df(v1: f64, n1: f64, v2: f64, n2: f64) -> f64 {
    let (a, b) = (v1 / n1, v2 / n2);
    (a + b) * (a + b) / (a * a / (n1 - 1.0) + b * b / (n2 - 1.0))
}

/// Power of the two-sided Welch t test at level `alpha` to detect a true difference
/// `gap` between two sides of `n1` and `n2` seeds whose true standard deviations are `s1`
/// and `s2`. The noncentral t's CDF uses Johnson and Kotz's normal approximation
/// (P(T' ≤ t) ≈ Φ((t (1 − 1/(4 df)) − δ) / √(1 + t² / (2 df)))), within 0.01 of the
/// exact power from 3 seeds a side (checked below against R's `power.t.test`).
pub fn welch_power(gap: f64, s1: f64, n1: f64, s2: f64, n2: f64, alpha: f64) -> f64 {
    let (v1, v2) = (s1 * s1, s2 * s2);
    let se = (v1 / n1 + v2 / n2).sqrt();
    let df = welch_df(v1, n1, v2, n2);
    let delta = gap.abs() / se;
    let tc = t_quantile(1.0 - alpha / 2.0, df);
    let below = |t: f64| {
        normal_cdf((t * (1.0 - 1.0 / (4.0 * df)) - delta) / (1.0 + t * t / (2.0 * df)).sqrt())
    };
    (1.0 - below(tc)) + below(-tc)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn near(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn quantiles_match_the_published_tables() {
        // Student's t, 97.5%: df 1, 2, 4, 9, 30 (any t table).
        for (df, q) in [
            (1.0, 12.7062),
            (2.0, 4.3027),
            (4.0, 2.7764),
            (9.0, 2.2622),
            (30.0, 2.0423),
        ] {
            assert!(
                near(t_quantile(0.975, df), q, 5e-4),
                "{df}: {}",
                t_quantile(0.975, df)
            );
        }
        assert!(near(t_quantile(0.95, 2.0), 2.9200, 5e-4));
        assert!(near(t_quantile(0.025, 4.0), -2.7764, 5e-4));
        // Chi-square: 2.5% and 97.5% at df 2 and 4, 10% and 90% at df 4.
        for (p, df, q) in [
            (0.025, 2.0, 0.0506),
            (0.975, 2.0, 7.3778),
            (0.025, 4.0, 0.4844),
            (0.975, 4.0, 11.1433),
            (0.1, 4.0, 1.0636),
            (0.9, 4.0, 7.7794),
        ] {
            assert!(
                near(chi2_quantile(p, df), q, 5e-4),
                "{p} {df}: {}",
                chi2_quantile(p, df)
            );
        }
        assert!(near(normal_quantile(0.975), 1.959964, 1e-5));
        assert!(near(normal_quantile(0.8), 0.841621, 1e-5));
        assert!(near(normal_cdf(-1.0), 0.158655, 1e-6));
        assert!(near(ln_gamma(5.0), 24f64.ln(), 1e-12));
        assert!(near(ln_gamma(0.5), std::f64::consts::PI.sqrt().ln(), 1e-12));
    }

    #[test]
    fn welch_power_matches_exact_power() {
        // R: power.t.test(n = 3, delta = 1, sd = 1) -> 0.1570; n = 10 -> 0.5620;
        // n = 5, delta = 2 -> 0.7905 (Student's test with equal sd: Welch's df is then
        // 2(n − 1), the same test).
        assert!(near(
            welch_power(1.0, 1.0, 3.0, 1.0, 3.0, 0.05),
            0.1570,
            0.01
        ));
        assert!(near(
            welch_power(1.0, 1.0, 10.0, 1.0, 10.0, 0.05),
            0.5620,
            0.01
        ));
        assert!(near(
            welch_power(2.0, 1.0, 5.0, 1.0, 5.0, 0.05),
            0.7905,
            0.01
        ));
        // More seeds, more power; no gap, the level itself.
        assert!(welch_power(1.0, 1.0, 20.0, 1.0, 20.0, 0.05) > 0.8);
        assert!(near(welch_power(0.0, 1.0, 5.0, 1.0, 5.0, 0.05), 0.05, 0.01));
    }
}
