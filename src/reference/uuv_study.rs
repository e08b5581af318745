//! The studies of the UUV shaft paper on the reference model ([`super::uuv`]): the modal
//! model of the clamped shaft ([`ModalModel::uuv`]), natural frequencies against coupling
//! stiffness beside the paper's Table 2, and the whole study a run must report
//! (`docs/reference-uuv.md`): masses, frequencies, forced response, impact tests. The analyses
//! themselves are the generic ones of [`crate::analyses::torsional`].
//!
//! ```
//! use driveline::analyses::torsional::ModalModel;
//! use driveline::reference::uuv;
//! let k = uuv::stiffness_from_nm_per_deg(300.0);
//! let modal = ModalModel::uuv(k, 2.5e-3).unwrap();
//! let f1 = modal.frequencies_hz()[0];
//! assert!((f1 / 335.0 - 1.0).abs() < 0.01); // the UUV shaft paper's Table 2
//! // quasi-static twist across the coupling under 1 N m: 1/k
//! let h = modal.coupling_receptance(0.0);
//! assert!((h.re * k - 1.0).abs() < 1e-9);
//! ```

use super::uuv;
use super::uuv::TorsionalFe;
use crate::analyses::tmm;
use crate::analyses::tmm::FreeVibrationOptions;
use crate::analyses::torsional::{
    ChainDofs, ForcedPoint, ImpactTest, ModalModel, TimeDomainOptions, TorsionalError,
    TridiagonalPencil, forced_closed_form, forced_time_domain, impact_test,
};
use serde::{Deserialize, Serialize};

// the generic forced responses are per unit end torque: the paper's ripple is 1 N m
const _: () = assert!(uuv::RIPPLE_TORQUE == crate::analyses::torsional::END_TORQUE);

impl ModalModel {
    /// Modes of the reference model for coupling stiffness `k` (N m/rad), elements of at
    /// most `max_element_length`, the paper's modal damping ([`uuv::MODAL_DAMPING`]),
    /// reported at the two hubs and the stern end.
    pub fn uuv(coupling_stiffness: f64, max_element_length: f64) -> Result<Self, TorsionalError> {
        let fe = TorsionalFe::new(coupling_stiffness, max_element_length)
            .map_err(|e| TorsionalError::InvalidInput(e.to_string()))?;
        let dofs = ChainDofs {
            drive_hub: fe.drive_hub,
            stern_hub: fe.stern_hub,
            end: fe.end,
        };
        let pencil = TridiagonalPencil {
            k_diag: fe.k_diag,
            k_off: fe.k_off,
            m_diag: fe.m_diag,
            m_off: fe.m_off,
        };
        Self::from_pencil(
            &pencil,
            dofs,
            coupling_stiffness,
            max_element_length,
            uuv::MODAL_DAMPING,
        )
    }
}

/// One row of the natural-frequency study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrequencyRow {
    /// coupling stiffness (N m/deg)
    pub stiffness_nm_per_deg: f64,
    /// first three natural frequencies by the exact transfer-matrix solution (Hz)
    pub exact_hz: [f64; 3],
    /// the same by the FE of the requested mesh (Hz)
    pub fe_hz: [f64; 3],
    /// the paper's Table 2 value (Hz), where given
    pub table2_hz: Option<f64>,
    /// relative error of the first exact frequency against Table 2 (model/paper - 1)
    pub table2_error: Option<f64>,
}

/// Natural frequencies against coupling stiffness (the trend of the paper's Table 2): the first three
/// of the clamped model for each `k` (N m/deg), exact (TMM) and FE (elements of at most
/// `max_element_length`).
pub fn natural_frequencies(
    stiffness_nm_per_deg: &[f64],
    max_element_length: f64,
) -> Result<Vec<FrequencyRow>, TorsionalError> {
    let mut rows = Vec::new();
    for &kd in stiffness_nm_per_deg {
        let k = uuv::stiffness_from_nm_per_deg(kd);
        if !(k.is_finite() && k > 0.0) {
            return Err(TorsionalError::InvalidInput(format!(
                "stiffness {kd} N m/deg"
            )));
        }
        let chain = uuv::torsional_chain(k, None);
        let fv = tmm::free_vibration(&chain, &FreeVibrationOptions::up_to(6000.0))?;
        let ex = fv.frequencies_hz();
        if ex.len() < 3 {
            return Err(TorsionalError::Eigen(format!(
                "fewer than three modes below 6 kHz at k = {kd} N m/deg"
            )));
        }
        let modal = ModalModel::uuv(k, max_element_length)?;
        let fe = modal.frequencies_hz();
        let t2 = uuv::TABLE2.iter().find(|(kk, _)| *kk == kd).map(|r| r.1);
        rows.push(FrequencyRow {
            stiffness_nm_per_deg: kd,
            exact_hz: [ex[0], ex[1], ex[2]],
            fe_hz: [fe[0], fe[1], fe[2]],
            table2_hz: t2,
            table2_error: t2.map(|t| ex[0] / t - 1.0),
        });
    }
    Ok(rows)
}

/// Options of [`uuv_study`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UuvStudyOptions {
    /// element length bound of the FE (m); `docs/reference-uuv.md` asks for at most 1.25 mm
    pub max_element_length: f64,
    /// stiffnesses of the forced-response study (N m/deg)
    pub forced_stiffness_nm_per_deg: Vec<f64>,
    /// orders of the forced-response study
    pub orders: Vec<u32>,
    /// time-domain runs (metrics of the simulated signal) besides the closed form
    pub time_domain: Option<TimeDomainOptions>,
    /// impact test `(record s, step s)`, run for each forced-response stiffness
    pub impact: Option<(f64, f64)>,
}

impl Default for UuvStudyOptions {
    fn default() -> Self {
        Self {
            max_element_length: 1.25e-3,
            forced_stiffness_nm_per_deg: vec![300.0, 1000.0],
            orders: vec![1, 2],
            time_domain: Some(TimeDomainOptions::default()),
            impact: Some((0.2, 1e-5)),
        }
    }
}

/// Everything `docs/reference-uuv.md` says a run must report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UuvStudyReport {
    /// mass and polar inertia of every part
    pub masses: uuv::MassReport,
    /// first three natural frequencies for k = 200..1000 N m/deg, with Table 2
    pub frequencies: Vec<FrequencyRow>,
    /// forced response: every stiffness x order x speed of the options
    pub forced: Vec<ForcedPoint>,
    /// impact tests `(k N m/deg, result)`
    pub impact: Vec<(f64, ImpactTest)>,
}

/// The whole study of the UUV shaft paper on the reference model (serde-serialisable for the command
/// line and reports).
pub fn uuv_study(opts: &UuvStudyOptions) -> Result<UuvStudyReport, TorsionalError> {
    let frequencies = natural_frequencies(&uuv::STIFFNESS_NM_PER_DEG, opts.max_element_length)?;
    let mut forced = Vec::new();
    let mut impact = Vec::new();
    for &kd in &opts.forced_stiffness_nm_per_deg {
        let model = ModalModel::uuv(uuv::stiffness_from_nm_per_deg(kd), opts.max_element_length)?;
        for &order in &opts.orders {
            for &rpm in &uuv::SPEEDS_RPM {
                let mut p = forced_closed_form(&model, rpm, order);
                p.stiffness_nm_per_deg = kd;
                if let Some(td) = &opts.time_domain {
                    p.time_domain = Some(forced_time_domain(&model, rpm, order, td)?.0);
                }
                forced.push(p);
            }
        }
        if let Some((dur, dt)) = opts.impact {
            impact.push((kd, impact_test(&model, dur, dt)?));
        }
    }
    Ok(UuvStudyReport {
        masses: uuv::mass_properties(),
        frequencies,
        forced,
        impact,
    })
}
