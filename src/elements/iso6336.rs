//! Gear mesh stiffness estimate by ISO 6336-1:2006, clause 9, method B: single stiffness
//! `c'` and mesh stiffness `c_gamma` of an external involute cylindrical gear pair, with the
//! transverse contact ratio from the geometry, and their conversion to the stiffness along
//! the line of action and the torsional stiffness referred to the pinion (SI).
//!
//! ISO 6336 quotes stiffnesses in N/(mm um) (force per unit face width per deflection);
//! `1 N/(mm um) = 1e9 N/m^2`. This module takes and returns SI everywhere except in the
//! fields named `*_iso`, which keep the standard's units for comparison with it.
//!
//! Equations (ISO 6336-1:2006, 9.3):
//! - `q' = C1 + C2/z_n1 + C3/z_n2 + C4 x1 + C5 x1/z_n1 + C6 x2 + C7 x2/z_n2 + C8 x1^2 +
//!   C9 x2^2` (mm um/N), `z_n = z / (cos^2 beta_b cos beta)`, valid for `x1 >= x2` and
//!   `-0.5 <= x1 + x2 <= 2`; `c'_th = 1/q'`;
//! - `c' = c'_th C_M C_R C_B cos(beta)` (times `(F_t K_A / b / 100)^0.25` below 100 N/mm),
//!   `C_M = 0.8`, `C_R = 1 + ln(b_s/b) / (5 exp(s_R / (5 m_n)))` (1 for solid blanks),
//!   `C_B = [1 + 0.5 (1.2 - h_fP/m_n)] [1 - 0.02 (20 deg - alpha_Pn)]`; other materials than
//!   steel/steel: times `E / E_st`, `E = 2 E1 E2 / (E1 + E2)`, `E_st = 206 GPa`;
//! - `c_gamma_alpha = c' (0.75 eps_alpha + 0.25)`, `c_gamma_beta = 0.85 c_gamma_alpha`.
//!
//! ```
//! use driveline::elements::iso6336::GearPair;
//! let pair = GearPair::spur(4e-3, 20, 40, 0.040);     // m_n = 4 mm, b = 40 mm
//! let s = pair.mesh_stiffness().unwrap();
//! assert!(s.single_stiffness_iso > 11.0 && s.single_stiffness_iso < 15.0); // N/(mm um)
//! let k = s.line_of_action_stiffness;                  // N/m
//! assert!((s.torsional_stiffness_pinion - k * s.base_radius_pinion.powi(2)).abs() < 1e-6 * s.torsional_stiffness_pinion);
//! ```

use std::f64::consts::PI;

/// ISO 6336-1:2006 Table 8 (method B), coefficients `C1 .. C9` of `q'` (mm um/N).
pub const Q_PRIME_COEFFICIENTS: [f64; 9] = [
    0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182,
];

/// ISO's reference modulus of steel, `E_st = 206 000 N/mm^2`, Pa.
pub const E_STEEL_ISO: f64 = 206.0e9;

/// `C_M`, the correction between the theoretical and measured single stiffness of solid
/// disc gears (ISO 6336-1, 9.3).
pub const C_M: f64 = 0.8;

/// N/(mm um) in SI (N/m^2).
pub const N_PER_MM_UM: f64 = 1e9;

/// Errors of the ISO 6336 stiffness estimate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IsoGearError {
    /// A geometric input is out of range.
    #[error("invalid gear geometry: {what}: {why}")]
    InvalidGeometry {
        /// which input
        what: &'static str,
        /// what is wrong
        why: String,
    },
    /// The profile shifts are outside the validity of the `q'` formula.
    #[error(
        "profile shifts x1 = {x1}, x2 = {x2} outside ISO 6336-1 validity (x1 >= x2, -0.5 <= x1 + x2 <= 2)"
    )]
    OutsideValidity {
        /// pinion shift
        x1: f64,
        /// wheel shift
        x2: f64,
    },
    /// The tip of one gear reaches below the base-circle tangent point of the other
    /// (involute interference).
    #[error("involute interference: the tip of the {0} engages below the mating base circle")]
    Interference(&'static str),
    /// The transverse contact ratio is below 1: the mesh is not continuous.
    #[error("transverse contact ratio {0} < 1")]
    ContactRatio(f64),
}

/// Gear blank (ISO 6336-1 gear blank factor `C_R`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum GearBlank {
    /// solid disc, `C_R = 1`
    Solid,
    /// rim on a central web
    Webbed {
        /// web thickness `b_s`, m
        web_thickness: f64,
        /// rim thickness `s_R`, m
        rim_thickness: f64,
    },
}

/// An external involute gear pair; index 0 is the pinion (fewer teeth), 1 the wheel.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GearPair {
    /// normal module `m_n`, m
    pub normal_module: f64,
    /// tooth numbers `[z1, z2]`, `z1 <= z2`
    pub teeth: [u32; 2],
    /// profile shift coefficients `[x1, x2]`
    pub profile_shift: [f64; 2],
    /// normal pressure angle of the basic rack `alpha_Pn`, rad (20 deg standard)
    pub normal_pressure_angle: f64,
    /// helix angle at the reference circle `beta`, rad (0 for spur)
    pub helix_angle: f64,
    /// common face width `b`, m (both helices of a double-helical gear)
    pub face_width: f64,
    /// addendum of the basic rack `h_aP / m_n` (1.0 standard)
    pub addendum_coefficient: f64,
    /// dedendum of the basic rack `h_fP / m_n` (1.25 standard), per gear
    pub dedendum_coefficient: [f64; 2],
    /// tip diameters `[d_a1, d_a2]`, m; `None` = `d + 2 m_n (h_aP/m_n + x)` (no tip shortening)
    pub tip_diameters: Option<[f64; 2]>,
    /// Young's moduli of pinion and wheel, Pa
    pub elastic_modulus: [f64; 2],
    /// gear blanks
    pub blanks: [GearBlank; 2],
    /// specific load `F_t K_A / b`, N/m; `None` = at least 100 N/mm (no reduction)
    pub specific_load: Option<f64>,
}

impl GearPair {
    /// A steel spur pair on the ISO 53 basic rack (20 deg, h_aP = m_n, h_fP = 1.25 m_n),
    /// no profile shift, solid blanks, `E = 206 GPa`.
    pub fn spur(normal_module: f64, z1: u32, z2: u32, face_width: f64) -> Self {
        Self {
            normal_module,
            teeth: [z1, z2],
            profile_shift: [0.0, 0.0],
            normal_pressure_angle: 20f64.to_radians(),
            helix_angle: 0.0,
            face_width,
            addendum_coefficient: 1.0,
            dedendum_coefficient: [1.25, 1.25],
            tip_diameters: None,
            elastic_modulus: [E_STEEL_ISO, E_STEEL_ISO],
            blanks: [GearBlank::Solid, GearBlank::Solid],
            specific_load: None,
        }
    }
}

/// Result of [`GearPair::mesh_stiffness`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MeshStiffness {
    /// minimum flexibility of a tooth pair `q'`, mm um/N
    pub q_prime_iso: f64,
    /// theoretical single stiffness `c'_th = 1/q'`, N/(mm um)
    pub theoretical_single_stiffness_iso: f64,
    /// gear blank factor `C_R` (mean of pinion and wheel)
    pub c_r: f64,
    /// basic rack factor `C_B` (mean of pinion and wheel)
    pub c_b: f64,
    /// material factor `E / E_st`
    pub material_ratio: f64,
    /// load factor `(F_t K_A / b / 100 N/mm)^0.25`, or 1
    pub load_factor: f64,
    /// single stiffness `c'`, N/(mm um)
    pub single_stiffness_iso: f64,
    /// mesh stiffness `c_gamma_alpha`, N/(mm um)
    pub mesh_stiffness_alpha_iso: f64,
    /// mesh stiffness `c_gamma_beta = 0.85 c_gamma_alpha`, N/(mm um)
    pub mesh_stiffness_beta_iso: f64,
    /// single stiffness `c'`, N/m^2 (per metre of face width)
    pub single_stiffness: f64,
    /// `c_gamma_alpha`, N/m^2
    pub mesh_stiffness_alpha: f64,
    /// `c_gamma_beta`, N/m^2
    pub mesh_stiffness_beta: f64,
    /// transverse contact ratio `eps_alpha`
    pub contact_ratio: f64,
    /// overlap ratio `eps_beta = b sin(beta) / (pi m_n)`
    pub overlap_ratio: f64,
    /// virtual tooth numbers `z_n`
    pub virtual_teeth: [f64; 2],
    /// transverse pressure angle `alpha_t`, rad
    pub transverse_pressure_angle: f64,
    /// working transverse pressure angle `alpha_wt`, rad
    pub working_pressure_angle: f64,
    /// base helix angle `beta_b`, rad
    pub base_helix_angle: f64,
    /// working centre distance `a_w`, m
    pub centre_distance: f64,
    /// base radii `[r_b1, r_b2]`, m
    pub base_radii: [f64; 2],
    /// pinion base radius `r_b1`, m
    pub base_radius_pinion: f64,
    /// stiffness along the transverse line of action `k = c_gamma_alpha b`, N/m
    pub line_of_action_stiffness: f64,
    /// torsional mesh stiffness referred to the pinion `K = c_gamma_alpha b r_b1^2`, N m/rad
    pub torsional_stiffness_pinion: f64,
}

/// ISO 6336-1 `q'` (mm um/N) from virtual tooth numbers and profile shifts; no validity
/// check (see [`GearPair::mesh_stiffness`]).
pub fn q_prime(zn1: f64, zn2: f64, x1: f64, x2: f64) -> f64 {
    let c = Q_PRIME_COEFFICIENTS;
    c[0] + c[1] / zn1
        + c[2] / zn2
        + c[3] * x1
        + c[4] * x1 / zn1
        + c[5] * x2
        + c[6] * x2 / zn2
        + c[7] * x1 * x1
        + c[8] * x2 * x2
}

/// ISO 6336-1 gear blank factor of one gear: 1 for a solid blank, else
/// `1 + ln(b_s/b) / (5 exp(s_R/(5 m_n)))` with `b_s/b` clamped to [0.2, 1.2] and
/// `s_R/m_n >= 1` as the standard prescribes.
pub fn gear_blank_factor(blank: GearBlank, face_width: f64, normal_module: f64) -> f64 {
    match blank {
        GearBlank::Solid => 1.0,
        GearBlank::Webbed {
            web_thickness,
            rim_thickness,
        } => {
            let bs = (web_thickness / face_width).clamp(0.2, 1.2);
            let sr = (rim_thickness / normal_module).max(1.0);
            1.0 + bs.ln() / (5.0 * (sr / 5.0).exp())
        }
    }
}

/// ISO 6336-1 basic rack factor of one gear `[1 + 0.5 (1.2 - h_fP/m_n)] [1 - 0.02 (20 -
/// alpha_Pn[deg])]`.
pub fn basic_rack_factor(dedendum_coefficient: f64, normal_pressure_angle: f64) -> f64 {
    (1.0 + 0.5 * (1.2 - dedendum_coefficient))
        * (1.0 - 0.02 * (20.0 - normal_pressure_angle.to_degrees()))
}

fn involute(a: f64) -> f64 {
    a.tan() - a
}

/// Inverse involute by Newton from `alpha = cbrt(3 inv)` (converges in a few steps for the
/// angles of gears, 0 to 60 deg).
fn inverse_involute(inv: f64) -> f64 {
    let mut a = (3.0 * inv).cbrt();
    for _ in 0..50 {
        let t = a.tan();
        let f = t - a - inv;
        let d = t * t; // d/da (tan a - a) = tan^2 a
        let step = f / d;
        a -= step;
        if step.abs() < 1e-15 {
            break;
        }
    }
    a
}

fn geo(what: &'static str, why: String) -> IsoGearError {
    IsoGearError::InvalidGeometry { what, why }
}

impl GearPair {
    /// Check the geometry (the ranges of ISO 6336-1 method B): the one validator of the
    /// pair's limits, used by the scenario validation and by [`GearPair::mesh_stiffness`].
    pub fn check(&self) -> Result<(), IsoGearError> {
        let pos = |what, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(geo(what, format!("must be finite and positive, got {v}")))
            }
        };
        pos("normal module", self.normal_module)?;
        pos("face width", self.face_width)?;
        pos("addendum coefficient", self.addendum_coefficient)?;
        for i in 0..2 {
            pos("dedendum coefficient", self.dedendum_coefficient[i])?;
            pos("elastic modulus", self.elastic_modulus[i])?;
            if !self.profile_shift[i].is_finite() {
                return Err(geo("profile shift", "must be finite".into()));
            }
            if let GearBlank::Webbed {
                web_thickness,
                rim_thickness,
            } = self.blanks[i]
            {
                pos("web thickness", web_thickness)?;
                pos("rim thickness", rim_thickness)?;
            }
        }
        let [z1, z2] = self.teeth;
        if z1 < 5 || z2 < 5 {
            return Err(geo(
                "tooth numbers",
                format!("at least 5 teeth each, got {z1}, {z2}"),
            ));
        }
        if z1 > z2 {
            return Err(geo(
                "tooth numbers",
                format!("index 0 is the pinion: z1 = {z1} must not exceed z2 = {z2}"),
            ));
        }
        let an = self.normal_pressure_angle;
        if !(an.is_finite() && an > 5f64.to_radians() && an < 45f64.to_radians()) {
            return Err(geo(
                "normal pressure angle",
                format!("must lie in (5, 45) deg, got {} deg", an.to_degrees()),
            ));
        }
        let b = self.helix_angle;
        if !(b.is_finite() && b.abs() < 45f64.to_radians()) {
            return Err(geo(
                "helix angle",
                format!("|beta| must be below 45 deg, got {} deg", b.to_degrees()),
            ));
        }
        if let Some(s) = self.specific_load
            && !(s.is_finite() && s > 0.0)
        {
            return Err(geo(
                "specific load",
                format!("must be finite and positive, got {s}"),
            ));
        }
        let [x1, x2] = self.profile_shift;
        if x1 < x2 || !(-0.5..=2.0).contains(&(x1 + x2)) {
            return Err(IsoGearError::OutsideValidity { x1, x2 });
        }
        Ok(())
    }

    /// ISO 6336-1 method B single and mesh stiffness, contact ratio and the SI conversions.
    pub fn mesh_stiffness(&self) -> Result<MeshStiffness, IsoGearError> {
        self.check()?;
        let mn = self.normal_module;
        let [z1, z2] = [self.teeth[0] as f64, self.teeth[1] as f64];
        let [x1, x2] = self.profile_shift;
        let an = self.normal_pressure_angle;
        let beta = self.helix_angle.abs();
        // transverse geometry (ISO 21771)
        let at = (an.tan() / beta.cos()).atan();
        let bb = (beta.tan() * at.cos()).atan();
        let mt = mn / beta.cos();
        let d = [z1 * mt, z2 * mt];
        let db = [d[0] * at.cos(), d[1] * at.cos()];
        let inv_wt = involute(at) + 2.0 * an.tan() * (x1 + x2) / (z1 + z2);
        if inv_wt <= 0.0 {
            return Err(geo(
                "profile shifts",
                format!("x1 + x2 = {} gives no working pressure angle", x1 + x2),
            ));
        }
        let awt = inverse_involute(inv_wt);
        let aw = 0.5 * (db[0] + db[1]) / awt.cos();
        let da = match self.tip_diameters {
            Some(t) => t,
            None => [
                d[0] + 2.0 * mn * (self.addendum_coefficient + x1),
                d[1] + 2.0 * mn * (self.addendum_coefficient + x2),
            ],
        };
        for i in 0..2 {
            if !(da[i].is_finite() && da[i] > db[i]) {
                return Err(geo(
                    "tip diameter",
                    format!(
                        "d_a{} = {:e} m must exceed the base diameter {:e} m",
                        i + 1,
                        da[i],
                        db[i]
                    ),
                ));
            }
        }
        // path of contact along the transverse line of action
        let ga1 = 0.5 * (da[0] * da[0] - db[0] * db[0]).sqrt();
        let ga2 = 0.5 * (da[1] * da[1] - db[1] * db[1]).sqrt();
        let line = aw * awt.sin(); // distance between the two base-circle tangent points
        if ga2 > line {
            return Err(IsoGearError::Interference("wheel"));
        }
        if ga1 > line {
            return Err(IsoGearError::Interference("pinion"));
        }
        let pbt = PI * mt * at.cos();
        let eps_a = (ga1 + ga2 - line) / pbt;
        if eps_a.is_nan() || eps_a < 1.0 {
            return Err(IsoGearError::ContactRatio(eps_a));
        }
        let eps_b = self.face_width * beta.sin() / (PI * mn);
        // ISO 6336-1 method B
        let zn = [
            z1 / (bb.cos().powi(2) * beta.cos()),
            z2 / (bb.cos().powi(2) * beta.cos()),
        ];
        let q = q_prime(zn[0], zn[1], x1, x2);
        let cth = 1.0 / q;
        let c_r = 0.5
            * (gear_blank_factor(self.blanks[0], self.face_width, mn)
                + gear_blank_factor(self.blanks[1], self.face_width, mn));
        let c_b = 0.5
            * (basic_rack_factor(self.dedendum_coefficient[0], an)
                + basic_rack_factor(self.dedendum_coefficient[1], an));
        let [e1, e2] = self.elastic_modulus;
        let material_ratio = 2.0 * e1 * e2 / (e1 + e2) / E_STEEL_ISO;
        let load_factor = match self.specific_load {
            // N/m -> N/mm
            Some(w) if w * 1e-3 < 100.0 => (w * 1e-3 / 100.0).powf(0.25),
            _ => 1.0,
        };
        let c1 = cth * C_M * c_r * c_b * beta.cos() * material_ratio * load_factor;
        let cga = c1 * (0.75 * eps_a + 0.25);
        let cgb = 0.85 * cga;
        let k = cga * N_PER_MM_UM * self.face_width;
        let rb1 = 0.5 * db[0];
        Ok(MeshStiffness {
            q_prime_iso: q,
            theoretical_single_stiffness_iso: cth,
            c_r,
            c_b,
            material_ratio,
            load_factor,
            single_stiffness_iso: c1,
            mesh_stiffness_alpha_iso: cga,
            mesh_stiffness_beta_iso: cgb,
            single_stiffness: c1 * N_PER_MM_UM,
            mesh_stiffness_alpha: cga * N_PER_MM_UM,
            mesh_stiffness_beta: cgb * N_PER_MM_UM,
            contact_ratio: eps_a,
            overlap_ratio: eps_b,
            virtual_teeth: zn,
            transverse_pressure_angle: at,
            working_pressure_angle: awt,
            base_helix_angle: bb,
            centre_distance: aw,
            base_radii: [0.5 * db[0], 0.5 * db[1]],
            base_radius_pinion: rb1,
            line_of_action_stiffness: k,
            torsional_stiffness_pinion: k * rb1 * rb1,
        })
    }
}
