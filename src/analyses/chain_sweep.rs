//! Parameter sweeps of a scenario's torsional chain (the UUV shaft paper's Table 2 and
//! Figs. 9-11: natural frequency against coupling stiffness, and the forced response over
//! stiffness x speed), on the study engine ([`crate::analyses::study`]).
//!
//! Each grid point sets the parameter on a copy of the spec ([`set_param`]), maps it to its
//! torsional transfer-matrix chain ([`from_spec::torsional_chain`]) and computes the first
//! [`SweepDef::modes`] natural frequencies; with speeds (rpm) it also computes, for each
//! excitation order `n`, the steady amplitude of the twist across the swept element under
//! a 1 N m harmonic torque at `n x rpm / 60` Hz on the last station of the chain
//! (reference-uuv.md, "Forced-response definition": the ripple at the stern end), with a
//! hysteretic loss factor [`SweepDef::loss_factor`] on every in-line spring.
//!
//! Points are numbered value-major, then speed, then order. Every point is a pure,
//! single-threaded function of the definition and its index, so a shard `i/n` ([`run`]
//! with a [`Shard`]) holds exactly the points of the whole sweep it claims and [`merge`]d
//! shards equal the whole sweep bit for bit.

use crate::analyses::study::{self, Shard, ShardRun, Study, StudyError};
use crate::analyses::tmm::from_spec::{self, SpecChain, SpecChainError};
use crate::analyses::tmm::{
    C64, FreeVibration, FreeVibrationOptions, Item, Point, ResponseOptions, TmmError,
    band_for_modes, forced_response, free_vibration,
};
use crate::spec::{CouplingKindSpec, ModelSpec, SpecError};
use serde::{Deserialize, Serialize};

/// `SweepDoc::kind` of a whole sweep.
pub const KIND_WHOLE: &str = "driveline-sweep";
/// `SweepDoc::kind` of one shard.
pub const KIND_SHARD: &str = "driveline-sweep-shard";

/// Errors of the chain sweeps.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ChainSweepError {
    /// The parameter is not `ELEMENT.ATTRIBUTE`.
    #[error("--param '{param}' is not ELEMENT.ATTRIBUTE")]
    ParamSyntax {
        /// the parameter as given
        param: String,
    },
    /// No coupling or torsional spring has the element's name.
    #[error("--param '{param}': no coupling or torsional spring named '{element}'")]
    UnknownElement {
        /// the parameter as given
        param: String,
        /// the element part
        element: String,
    },
    /// The coupling's type has no torsional spring.
    #[error("coupling '{element}' is a {kind} coupling: it has no torsional spring to sweep")]
    NoTorsionalSpring {
        /// the coupling
        element: String,
        /// its type (`type="..."`)
        kind: &'static str,
    },
    /// The element has no such sweepable attribute.
    #[error("{element_kind} '{element}': cannot sweep '{attribute}' ({accepted})")]
    UnknownAttribute {
        /// `coupling` or `torsional_spring`
        element_kind: &'static str,
        /// the element
        element: String,
        /// the attribute part
        attribute: String,
        /// the attributes it has
        accepted: &'static str,
    },
    /// The swept element is not one of the chain's in-line springs.
    #[error("'{element}' is not an in-line spring of the torsional chain")]
    NotInChain {
        /// the element
        element: String,
    },
    /// The value breaks the attribute's rule.
    #[error(transparent)]
    Attribute(SpecError),
    /// The spec has no torsional chain.
    #[error(transparent)]
    Chain(#[from] SpecChainError),
    /// A transfer-matrix analysis failed.
    #[error(transparent)]
    Tmm(#[from] TmmError),
    /// Fewer natural frequencies than asked for below the search limit.
    #[error("only {found} natural frequencies below 1 MHz")]
    TooFewModes {
        /// how many were found
        found: usize,
    },
    /// The forced response lacks a station of the chain.
    #[error("station '{station}' not in the response")]
    MissingStation {
        /// the station
        station: String,
    },
    /// A forced-response point failed.
    #[error("point {index} ({rpm} rpm, order {order}): {source}")]
    Point {
        /// grid index
        index: usize,
        /// shaft speed (rpm)
        rpm: f64,
        /// excitation order
        order: u32,
        /// the failure
        source: Box<ChainSweepError>,
    },
    /// No natural frequency asked for.
    #[error("sweep definition: at least one natural frequency per point")]
    NoModes,
    /// A speed is not finite and positive.
    #[error("sweep definition: speed {rpm} rpm must be > 0")]
    Speed {
        /// the speed (rpm)
        rpm: f64,
    },
    /// Order 0 among the orders.
    #[error("sweep definition: order 0 has no excitation frequency")]
    ZeroOrder,
    /// The loss factor is negative or not finite.
    #[error("sweep definition: loss factor {value} must be >= 0")]
    LossFactor {
        /// the loss factor
        value: f64,
    },
    /// A document given to [`merge`] is a whole sweep.
    #[error("a document is a whole sweep, not a shard")]
    NotAShard {
        /// its position among the documents
        position: usize,
    },
    /// The shards do not fit together.
    #[error(transparent)]
    Study(#[from] StudyError),
}

/// The definition of a sweep (everything a point depends on).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepDef {
    /// scenario name
    pub scenario: String,
    /// where it was read
    pub file: String,
    /// `ELEMENT.ATTRIBUTE`
    pub param: String,
    /// values (SI)
    pub values: Vec<f64>,
    /// speeds (rpm); empty: natural frequencies only
    pub speeds_rpm: Vec<f64>,
    /// excitation orders
    pub orders: Vec<u32>,
    /// natural frequencies per point
    pub modes: usize,
    /// loss factor of the forced response
    pub loss_factor: f64,
}

impl SweepDef {
    /// Number of grid points.
    pub fn len(&self) -> usize {
        if self.speeds_rpm.is_empty() {
            self.values.len()
        } else {
            self.values.len() * self.speeds_rpm.len() * self.orders.len()
        }
    }

    /// Whether the grid is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// `(value index, (speed index, order index))` of point `i`; no speed and order
    /// without speeds.
    pub fn indices(&self, i: usize) -> (usize, Option<(usize, usize)>) {
        if self.speeds_rpm.is_empty() {
            return (i, None);
        }
        let (ns, no) = (self.speeds_rpm.len(), self.orders.len());
        (i / (ns * no), Some(((i / no) % ns, i % no)))
    }

    /// Check the numbers a point relies on (the parameter is checked by [`set_param`]).
    pub fn validate(&self) -> Result<(), ChainSweepError> {
        if self.modes == 0 {
            return Err(ChainSweepError::NoModes);
        }
        if let Some(&rpm) = self
            .speeds_rpm
            .iter()
            .find(|s| !(s.is_finite() && **s > 0.0))
        {
            return Err(ChainSweepError::Speed { rpm });
        }
        if self.orders.contains(&0) {
            return Err(ChainSweepError::ZeroOrder);
        }
        if !(self.loss_factor.is_finite() && self.loss_factor >= 0.0) {
            return Err(ChainSweepError::LossFactor {
                value: self.loss_factor,
            });
        }
        Ok(())
    }
}

impl Study for SweepDef {
    fn point_count(&self) -> usize {
        self.len()
    }
}

/// One grid point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// grid index
    pub index: usize,
    /// parameter value (SI)
    pub value: f64,
    /// first natural frequencies (Hz)
    pub frequencies_hz: Vec<f64>,
    /// shaft speed (rpm), with speeds
    pub rpm: Option<f64>,
    /// excitation order
    pub order: Option<u32>,
    /// excitation frequency (Hz)
    pub excitation_hz: Option<f64>,
    /// steady twist amplitude across the swept element (rad)
    pub twist_amplitude_rad: Option<f64>,
    /// the same in degrees (the UUV shaft paper's unit)
    pub twist_amplitude_deg: Option<f64>,
}

/// A sweep, or one shard of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepDoc {
    /// [`KIND_WHOLE`] or [`KIND_SHARD`]
    pub kind: String,
    /// the definition
    pub sweep: SweepDef,
    /// which shard (none for a whole sweep)
    pub shard: Option<Shard>,
    /// the points, ascending index
    pub points: Vec<SweepPoint>,
}

/// Set `param` (`ELEMENT.ATTRIBUTE`) to `value` on `spec`: a coupling's
/// `torsional_stiffness` or `torsional_damping`, a torsional spring's `stiffness` or
/// `damping` (the attributes of the torsional chain's in-line springs), through
/// [`ModelSpec::set_attribute`] (which checks the attribute's rule).
pub fn set_param(spec: &mut ModelSpec, param: &str, value: f64) -> Result<(), ChainSweepError> {
    let (el, attr) = param
        .split_once('.')
        .ok_or_else(|| ChainSweepError::ParamSyntax {
            param: param.to_string(),
        })?;
    let unknown = |element_kind, accepted| ChainSweepError::UnknownAttribute {
        element_kind,
        element: el.to_string(),
        attribute: attr.to_string(),
        accepted,
    };
    if let Some(c) = spec.couplings.iter().find(|c| c.name == el) {
        if matches!(
            c.kind,
            CouplingKindSpec::Flange | CouplingKindSpec::Fluid { .. }
        ) {
            return Err(ChainSweepError::NoTorsionalSpring {
                element: el.to_string(),
                kind: c.kind.type_name(),
            });
        }
        if !matches!(attr, "torsional_stiffness" | "torsional_damping") {
            return Err(unknown(
                "coupling",
                "torsional_stiffness, torsional_damping",
            ));
        }
    } else if spec.torsional_springs.iter().any(|s| s.name == el) {
        if !matches!(attr, "stiffness" | "damping") {
            return Err(unknown("torsional_spring", "stiffness, damping"));
        }
    } else {
        return Err(ChainSweepError::UnknownElement {
            param: param.to_string(),
            element: el.to_string(),
        });
    }
    spec.set_attribute(el, attr, value)
        .map_err(ChainSweepError::Attribute)
}

/// The chain of `spec` with `param` = `value`, and the index of the swept element's spring.
fn chain_for(
    spec: &ModelSpec,
    def: &SweepDef,
    value: f64,
) -> Result<(SpecChain, usize), ChainSweepError> {
    let mut s = spec.clone();
    set_param(&mut s, &def.param, value)?;
    let c = from_spec::torsional_chain(&s)?;
    let el = def.param.split('.').next().unwrap_or("");
    let j = c
        .springs
        .iter()
        .position(|(names, _, _)| names.iter().any(|n| n == el))
        .ok_or_else(|| ChainSweepError::NotInChain {
            element: el.to_string(),
        })?;
    Ok((c, j))
}

/// Free vibration of `c` up to a band holding at least `n` natural frequencies, with mode
/// shapes: the one search of the `tmm` command and the sweeps, so that both report the
/// same frequencies. The band is widened 4x at a time from 100 Hz to 1 MHz until the
/// checking FE model holds `n` eigenvalues, then cut down to the FE model's `n`-th
/// eigenvalue plus 5 % ([`band_for_modes`]): the root search and its FE cross-check then
/// cover the modes reported (and those within the margin), not every mode below the first
/// band tried (a 218 m, 62 mm line has 179 bending modes below 100 Hz). The shapes of a
/// flexible body's line are sampled at every node of its FE mesh
/// ([`from_spec::LineAxis::node_spacing`]).
pub fn first_modes(c: &SpecChain, n: usize) -> Result<FreeVibration, ChainSweepError> {
    let search = |top: f64| {
        let mut o = FreeVibrationOptions::up_to(top);
        o.mode_shapes = true;
        // a line's shapes at every node of its FE mesh
        o.sample_spacing = c.axis.as_ref().map(|a| a.node_spacing);
        free_vibration(&c.chain, &o)
    };
    let mut f_max = 100.0;
    loop {
        if let Some(top) = band_for_modes(&c.chain, n, f_max)? {
            let fv = search(top)?;
            if fv.frequencies_hz().len() >= n {
                return Ok(fv);
            }
            // the cut band's own count placed a root above it: the whole band
            let fv = search(f_max)?;
            if fv.frequencies_hz().len() >= n {
                return Ok(fv);
            }
        }
        if f_max >= 1e6 {
            let found = search(f_max)?.frequencies_hz().len();
            return Err(ChainSweepError::TooFewModes { found });
        }
        f_max *= 4.0;
    }
}

fn first_frequencies(c: &SpecChain, n: usize) -> Result<Vec<f64>, ChainSweepError> {
    let fv = first_modes(c, n)?;
    Ok(fv.frequencies_hz().into_iter().take(n).collect())
}

/// The twist amplitude across spring `j` of `c` under 1 N m at `f_hz` on the last station.
fn twist_amplitude(c: &SpecChain, j: usize, f_hz: f64, eta: f64) -> Result<f64, ChainSweepError> {
    let mut chain = c.chain.clone();
    for it in &mut chain.items {
        if let Item::Point(Point::Series(s)) = it {
            s.loss_factor = eta;
        }
    }
    chain
        .items
        .push(Item::Point(Point::Force(C64::new(1.0, 0.0))));
    let r = forced_response(&chain, f_hz, &ResponseOptions::default())?;
    let at = |name: &str| {
        r.at(name)
            .map(|s| s[0])
            .ok_or_else(|| ChainSweepError::MissingStation {
                station: name.to_string(),
            })
    };
    Ok((at(&c.stations[j + 1])? - at(&c.stations[j])?).norm())
}

/// A value's chain, its swept spring and its natural frequencies.
struct PerValue {
    chain: SpecChain,
    spring: usize,
    frequencies_hz: Vec<f64>,
}

/// Compute the points `idx` of a sweep of `spec` (in parallel): chains and frequencies
/// once per value that a point needs, then the points. The first failure in grid order is
/// returned.
pub fn compute(
    spec: &ModelSpec,
    def: &SweepDef,
    idx: &[usize],
) -> Result<Vec<SweepPoint>, ChainSweepError> {
    def.validate()?;
    let mut need: Vec<usize> = idx.iter().map(|&i| def.indices(i).0).collect();
    need.sort_unstable();
    need.dedup();
    let built = study::evaluate(&need, true, |iv| -> Result<PerValue, ChainSweepError> {
        let (chain, spring) = chain_for(spec, def, def.values[iv])?;
        let frequencies_hz = first_frequencies(&chain, def.modes)?;
        Ok(PerValue {
            chain,
            spring,
            frequencies_hz,
        })
    })?;
    let mut per_value: Vec<Option<PerValue>> = (0..def.values.len()).map(|_| None).collect();
    for (iv, v) in need.into_iter().zip(built) {
        per_value[iv] = Some(v);
    }
    study::evaluate(idx, true, |i| {
        let (iv, so) = def.indices(i);
        let v = per_value[iv]
            .as_ref()
            .expect("a chain for every value a point needs");
        let mut p = SweepPoint {
            index: i,
            value: def.values[iv],
            frequencies_hz: v.frequencies_hz.clone(),
            rpm: None,
            order: None,
            excitation_hz: None,
            twist_amplitude_rad: None,
            twist_amplitude_deg: None,
        };
        if let Some((is, io)) = so {
            let (rpm, n) = (def.speeds_rpm[is], def.orders[io]);
            let fx = rpm / 60.0 * f64::from(n);
            let a = twist_amplitude(&v.chain, v.spring, fx, def.loss_factor).map_err(|e| {
                ChainSweepError::Point {
                    index: i,
                    rpm,
                    order: n,
                    source: Box::new(e),
                }
            })?;
            p.rpm = Some(rpm);
            p.order = Some(n);
            p.excitation_hz = Some(fx);
            p.twist_amplitude_rad = Some(a);
            p.twist_amplitude_deg = Some(a.to_degrees());
        }
        Ok(p)
    })
}

/// The whole sweep of `spec` (no `shard`) or one shard of it, as a document.
pub fn run(
    spec: &ModelSpec,
    def: SweepDef,
    shard: Option<Shard>,
) -> Result<SweepDoc, ChainSweepError> {
    let idx = study::indices(def.len(), shard)?;
    let points = compute(spec, &def, &idx)?;
    Ok(SweepDoc {
        kind: if shard.is_some() {
            KIND_SHARD
        } else {
            KIND_WHOLE
        }
        .into(),
        sweep: def,
        shard,
        points,
    })
}

/// Join shard documents into the whole sweep ([`study::merge`]; every document must be a
/// shard).
pub fn merge(docs: Vec<SweepDoc>) -> Result<SweepDoc, ChainSweepError> {
    let runs = docs
        .into_iter()
        .enumerate()
        .map(|(position, d)| {
            let shard = d.shard.ok_or(ChainSweepError::NotAShard { position })?;
            Ok(ShardRun {
                study: d.sweep,
                shard,
                points: d.points.into_iter().map(|p| (p.index, p)).collect(),
            })
        })
        .collect::<Result<Vec<_>, ChainSweepError>>()?;
    let (sweep, points) = study::merge(runs)?;
    Ok(SweepDoc {
        kind: KIND_WHOLE.into(),
        sweep,
        shard: None,
        points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn def(len: usize) -> SweepDef {
        SweepDef {
            scenario: "s".into(),
            file: "s.urdf".into(),
            param: "c.torsional_stiffness".into(),
            values: (0..len).map(|v| v as f64).collect(),
            speeds_rpm: Vec::new(),
            orders: vec![1],
            modes: 1,
            loss_factor: 0.04,
        }
    }

    fn shard(d: &SweepDef, i: usize, n: usize) -> SweepDoc {
        let s = Shard::new(i, n).unwrap();
        SweepDoc {
            kind: KIND_SHARD.into(),
            sweep: d.clone(),
            shard: Some(s),
            points: study::indices(d.len(), Some(s))
                .unwrap()
                .into_iter()
                .map(|k| SweepPoint {
                    index: k,
                    value: d.values[k],
                    frequencies_hz: vec![k as f64],
                    rpm: None,
                    order: None,
                    excitation_hz: None,
                    twist_amplitude_rad: None,
                    twist_amplitude_deg: None,
                })
                .collect(),
        }
    }

    #[test]
    fn merge_needs_shard_documents_of_one_sweep() {
        let d = def(5);
        let whole = merge(vec![shard(&d, 1, 2), shard(&d, 0, 2)]).unwrap();
        assert_eq!(whole.kind, KIND_WHOLE);
        assert_eq!(whole.shard, None);
        assert!(whole.points.iter().enumerate().all(|(i, p)| p.index == i));
        let e = merge(vec![shard(&d, 0, 2), whole]).unwrap_err();
        assert!(
            matches!(e, ChainSweepError::NotAShard { position: 1 }),
            "{e}"
        );
        let e = merge(vec![shard(&d, 0, 2), shard(&def(6), 1, 2)]).unwrap_err();
        assert!(
            matches!(e, ChainSweepError::Study(StudyError::DifferentStudies)),
            "{e}"
        );
        let e = merge(vec![shard(&d, 0, 2)]).unwrap_err();
        assert_eq!(e.to_string(), "shard 1/2 is missing");
    }

    #[test]
    fn definitions_are_checked() {
        let mut d = def(2);
        assert!(d.validate().is_ok());
        d.speeds_rpm = vec![100.0, -1.0];
        assert!(matches!(
            d.validate(),
            Err(ChainSweepError::Speed { rpm: -1.0 })
        ));
        d.speeds_rpm.clear();
        d.modes = 0;
        assert!(d.validate().is_err());
    }
}
