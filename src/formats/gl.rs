//! OpenGL's fixed-function lighting parameters (GL 2.1 §2.14.1) as phong's lights, material,
//! scene ambient and viewer: a port of `glLight*`/`glMaterial*`/`glLightModel*` code is
//! mechanical. Every parameter has GL's default value and is checked against GL's range (or
//! phong's, where phong's is narrower: each such case is a line of the table below); an error
//! names the GL parameter ([`Field::GlSpotCutoff`] reads `glLight(GL_SPOT_CUTOFF)`) and the value.
//!
//! | GL | phong |
//! | --- | --- |
//! | `GL_POSITION` `(x, y, z, w)`, `w ≠ 0` | [`Light::point`] at `(x, y, z)/w` |
//! | `GL_POSITION` with `w = 0` | [`Light::directional`] towards `(x, y, z)` (no attenuation, as GL) |
//! | `GL_AMBIENT`, `GL_DIFFUSE`, `GL_SPECULAR` of a light | [`Light::with_colors`]`(a_cl, d_cl, s_cl)` (decision 20) |
//! | `GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION` | [`Attenuation::opengl`] (`(1, 0, 0)`, GL's default, is [`Attenuation::NONE`]: the same factor 1) |
//! | `GL_SPOT_DIRECTION`, `GL_SPOT_EXPONENT`, `GL_SPOT_CUTOFF` | [`Cone::gl`] (cutoff 180: no cone, and the direction is not read) |
//! | `GL_AMBIENT`, `GL_DIFFUSE`, `GL_SPECULAR`, `GL_EMISSION`, `GL_SHININESS` of a material | [`Material::new`] with [`Material::with_emission`], and [`Specular::BlinnPhong`]: GL's specular term is `(n·ĥ)^s` with the half vector |
//! | `GL_LIGHT_MODEL_AMBIENT` | the scene's `I_a` ([`LightModel::scene_ambient`]) |
//! | `GL_LIGHT_MODEL_LOCAL_VIEWER` | [`Viewer::Local`] at the eye, `(0, 0, 0)`, or [`Viewer::GL_INFINITE`] (GL's default, decision 19) |
//! | `GL_LIGHT_MODEL_COLOR_CONTROL` | [`Shader::shade`] (`GL_SINGLE_COLOR`) or [`Shader::shade_separate`] (`GL_SEPARATE_SPECULAR_COLOR`, decision 21); [`LightModel::shade`] picks one and clamps as GL does |
//! | `GL_LIGHT_MODEL_TWO_SIDE` | [`Scene::two_sided`](crate::Scene::two_sided) with the front and back materials, and [`LightModel::shade_sided`] for the side the caller's rasteriser sees (decision 23) |
//!
//! Where phong's range is narrower than GL's (**decision 22** of the crate docs): a colour band
//! below 0 or above [`value_limit`](crate::value_limit) (GL takes any float; phong's terms are
//! light, `≥ 0`); `GL_CONSTANT_ATTENUATION` below `1/value_limit` where the light is positional
//! (GL's factor at the light is then unbounded; phong's OpenGL attenuation keeps `1/c0`
//! finite). The alpha component of every colour is taken and not shaded: GL's lit alpha is the
//! material's diffuse alpha ([`MaterialParams::alpha`]). Positions and directions are in eye
//! coordinates, as GL stores them (transformed by the modelview matrix current at the
//! `glLight` call): the caller applies its matrices. The normal is normalised, as under
//! `GL_NORMALIZE`; points and normals are the vertex's in eye coordinates.
//!
//! ```
//! use phong::gl::{LightModel, LightParams, MaterialParams};
//! use phong::{Scene, Vec3};
//! // glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 1, 0}); the rest GL's defaults.
//! let lights = [LightParams { position: [0.0_f32, 0.0, 1.0, 0.0], ..LightParams::light0() }.light()?];
//! let model = LightModel::default(); // GL_LIGHT_MODEL_AMBIENT (0.2, 0.2, 0.2, 1), infinite viewer
//! let scene = Scene::new(model.scene_ambient()?, &lights)?;
//! let m = MaterialParams::default().material()?; // ambient 0.2, diffuse 0.8, no specular
//! let color = model.shade(&scene.shader(&m), Vec3::ZERO, Vec3::Z);
//! // e + a_cm·a_cs + d_cm·d_cl·(n·VP) = 0 + 0.2·0.2 + 0.8·1·1, in f32.
//! assert_eq!(color.primary[0], 0.2_f32 * 0.2 + 0.8);
//! assert_eq!(color.secondary[0], 0.0); // GL_SINGLE_COLOR: no secondary colour
//! # Ok::<(), phong::Error>(())
//! ```

use crate::model::error::{Error, Field, Problem};
use crate::{
    Attenuation, Cone, Light, Material, Normalizer, Power, Real, Selection, Separate, Shader, Side,
    Spectrum, Specular, TwoSided, Vec3, Viewer,
};

/// One light's `glLight*` parameters, as `glGetLightfv` would return them (GL 2.1 table 6.10),
/// in eye coordinates. [`light0`](Self::light0) and [`Default`] are GL's initial values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightParams<T> {
    /// `GL_AMBIENT` (`a_cl`), RGBA; default `(0, 0, 0, 1)`.
    pub ambient: [T; 4],
    /// `GL_DIFFUSE` (`d_cl`), RGBA; default `(1, 1, 1, 1)` for `GL_LIGHT0`, `(0, 0, 0, 1)` for
    /// the others.
    pub diffuse: [T; 4],
    /// `GL_SPECULAR` (`s_cl`), RGBA; defaults as `diffuse`.
    pub specular: [T; 4],
    /// `GL_POSITION` (`P_pli`) with its `w`; default `(0, 0, 1, 0)`: a directional light
    /// towards `+z`.
    pub position: [T; 4],
    /// `GL_SPOT_DIRECTION` (`s_dli`); default `(0, 0, −1)`.
    pub spot_direction: [T; 3],
    /// `GL_SPOT_EXPONENT` (`s_rli`), `[0, 128]`; default 0.
    pub spot_exponent: T,
    /// `GL_SPOT_CUTOFF` (`c_rli`) in degrees, `[0, 90]` or 180; default 180 (no cone).
    pub spot_cutoff: T,
    /// `GL_CONSTANT_ATTENUATION` (`k_0i`); default 1.
    pub constant_attenuation: T,
    /// `GL_LINEAR_ATTENUATION` (`k_1i`); default 0.
    pub linear_attenuation: T,
    /// `GL_QUADRATIC_ATTENUATION` (`k_2i`); default 0.
    pub quadratic_attenuation: T,
}

/// GL's initial values for `GL_LIGHT1` … `GL_LIGHT7`: black diffuse and specular.
impl<T: Real> Default for LightParams<T> {
    fn default() -> Self {
        let black = [T::ZERO, T::ZERO, T::ZERO, T::ONE];
        Self {
            ambient: black,
            diffuse: black,
            specular: black,
            position: [T::ZERO, T::ZERO, T::ONE, T::ZERO],
            spot_direction: [T::ZERO, T::ZERO, -T::ONE],
            spot_exponent: T::ZERO,
            spot_cutoff: T::from_f64(180.0),
            constant_attenuation: T::ONE,
            linear_attenuation: T::ZERO,
            quadratic_attenuation: T::ZERO,
        }
    }
}

impl<T: Real> LightParams<T> {
    /// GL's initial values for `GL_LIGHT0`: white diffuse and specular, the rest as
    /// [`Default`].
    #[must_use]
    pub fn light0() -> Self {
        let white = [T::ONE; 4];
        Self {
            diffuse: white,
            specular: white,
            ..Self::default()
        }
    }

    /// The light as GL shades it (the module's table).
    ///
    /// # Errors
    /// A value outside GL's range or phong's (decision 22), naming the GL parameter: a
    /// non-finite position, or `w = 0` with `(x, y, z) = 0` ([`Field::GlPosition`]); a colour
    /// band not finite, negative or too large ([`Field::GlLightAmbient`],
    /// [`Field::GlLightDiffuse`], [`Field::GlLightSpecular`], with the band); a spot exponent
    /// outside `[0, 128]`, a cutoff neither in `[0, 90]` nor 180 ([`Field::GlSpotExponent`],
    /// [`Field::GlSpotCutoff`]), a zero or non-finite spot direction where the cutoff is not
    /// 180 ([`Field::GlSpotDirection`]); an attenuation coefficient negative or not finite, or
    /// a constant one below `1/value_limit` for a positional light
    /// ([`Field::GlConstantAttenuation`], [`Field::GlLinearAttenuation`],
    /// [`Field::GlQuadraticAttenuation`]).
    ///
    /// ```
    /// use phong::gl::LightParams;
    /// use phong::{Field, Problem};
    /// let e = LightParams { spot_cutoff: 120.0_f32, ..LightParams::light0() }.light().unwrap_err();
    /// assert_eq!((e.field(), e.value(), e.problem()), (Field::GlSpotCutoff, 120.0, Problem::NotACutoff));
    /// assert_eq!(e.to_string(), "glLight(GL_SPOT_CUTOFF) is 120, but it must be in [0, 90] or exactly 180");
    /// ```
    pub fn light(&self) -> Result<Light<T, 3>, Error> {
        let [x, y, z, w] = self.position;
        let at = Vec3::new(x, y, z);
        let rename = |from: Field, to: Field| move |e: Error| e.renamed(from, to);
        let light = if w == T::ZERO {
            Light::directional(at, Spectrum::ZERO)
                .map_err(rename(Field::LightDirection, Field::GlPosition))?
        } else {
            if !w.is_finite() {
                return Err(Error::new(
                    Field::GlPosition,
                    Some(3),
                    w.to_f64(),
                    Problem::NotFinite,
                ));
            }
            let attenuation = self.attenuation()?;
            Light::point(Vec3::new(x / w, y / w, z / w), Spectrum::ZERO, attenuation)
                .map_err(rename(Field::LightPosition, Field::GlPosition))?
        };
        let rgb = |c: [T; 4]| Spectrum::from([c[0], c[1], c[2]]);
        let light = light
            .with_colors(rgb(self.ambient), rgb(self.diffuse), rgb(self.specular))
            .map_err(|e| {
                e.renamed(Field::LightAmbient, Field::GlLightAmbient)
                    .renamed(Field::LightIntensity, Field::GlLightDiffuse)
                    .renamed(Field::LightSpecular, Field::GlLightSpecular)
            })?;
        Ok(match self.cone()? {
            Some(cone) => light.with_cone(cone),
            None => light,
        })
    }

    /// The light's attenuation, `(1, 0, 0)` as none.
    fn attenuation(&self) -> Result<Attenuation<T>, Error> {
        let k = [
            self.constant_attenuation,
            self.linear_attenuation,
            self.quadratic_attenuation,
        ];
        if k == [T::ONE, T::ZERO, T::ZERO] {
            return Ok(Attenuation::NONE);
        }
        Attenuation::opengl(k[0], k[1], k[2]).map_err(|e| {
            e.renamed(Field::AttenuationConstant, Field::GlConstantAttenuation)
                .renamed(Field::AttenuationLinear, Field::GlLinearAttenuation)
                .renamed(Field::AttenuationQuadratic, Field::GlQuadraticAttenuation)
        })
    }

    /// The light's cone: none for a cutoff of 180 (after the exponent's check, which GL makes
    /// whatever the cutoff).
    fn cone(&self) -> Result<Option<Cone<T>>, Error> {
        let [x, y, z] = self.spot_direction;
        let renamed = |e: Error| {
            e.renamed(Field::SpotDirection, Field::GlSpotDirection)
                .renamed(Field::SpotExponent, Field::GlSpotExponent)
                .renamed(Field::SpotCutoff, Field::GlSpotCutoff)
        };
        // With a cutoff of 180 GL reads no direction: any placeholder checks the rest.
        let direction = if self.spot_cutoff == T::from_f64(180.0) {
            Vec3::Z
        } else {
            Vec3::new(x, y, z)
        };
        let cone = Cone::gl(direction, self.spot_exponent, self.spot_cutoff).map_err(renamed)?;
        Ok((self.spot_cutoff != T::from_f64(180.0)).then_some(cone))
    }
}

/// A material's `glMaterial*` parameters for the side it lights (GL 2.1 table 6.11);
/// [`Default`] is GL's initial material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialParams<T> {
    /// `GL_AMBIENT` (`a_cm`), RGBA; default `(0.2, 0.2, 0.2, 1)`.
    pub ambient: [T; 4],
    /// `GL_DIFFUSE` (`d_cm`), RGBA; default `(0.8, 0.8, 0.8, 1)`. Its alpha is the lit
    /// colour's alpha.
    pub diffuse: [T; 4],
    /// `GL_SPECULAR` (`s_cm`), RGBA; default `(0, 0, 0, 1)`.
    pub specular: [T; 4],
    /// `GL_EMISSION` (`e_cm`), RGBA; default `(0, 0, 0, 1)`.
    pub emission: [T; 4],
    /// `GL_SHININESS` (`s_rm`), `[0, 128]`; default 0.
    pub shininess: T,
}

/// GL's initial material.
impl<T: Real> Default for MaterialParams<T> {
    fn default() -> Self {
        let grey = |g: f64| [T::from_f64(g), T::from_f64(g), T::from_f64(g), T::ONE];
        Self {
            ambient: grey(0.2),
            diffuse: grey(0.8),
            specular: grey(0.0),
            emission: grey(0.0),
            shininess: T::ZERO,
        }
    }
}

impl<T: Real> MaterialParams<T> {
    /// The material as GL shades it: Blinn–Phong with `ν = GL_SHININESS`, emission `e_cm`.
    ///
    /// # Errors
    /// A colour band not finite, negative or too large ([`Field::GlMaterialAmbient`],
    /// [`Field::GlMaterialDiffuse`], [`Field::GlMaterialSpecular`],
    /// [`Field::GlMaterialEmission`], with the band), or `R_d + R_w` too large
    /// ([`Field::MaterialReflectance`]); a shininess outside `[0, 128]`
    /// ([`Field::GlShininess`], [`Problem::NotBetween`]).
    ///
    /// ```
    /// use phong::gl::MaterialParams;
    /// use phong::{Field, Problem, Specular};
    /// let brass = MaterialParams { specular: [0.99_f32, 0.94, 0.81, 1.0], shininess: 27.9, ..MaterialParams::default() };
    /// assert_eq!(brass.material()?.specular_model(), Specular::BlinnPhong);
    /// let e = MaterialParams { shininess: 200.0_f32, ..brass }.material().unwrap_err();
    /// assert_eq!((e.field(), e.problem()), (Field::GlShininess, Problem::NotBetween { min: 0.0, max: 128.0 }));
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn material(&self) -> Result<Material<T, 3>, Error> {
        let s = self.shininess.to_f64();
        if !(0.0..=128.0).contains(&s) {
            let problem = if s.is_nan() {
                Problem::NotFinite
            } else {
                Problem::NotBetween {
                    min: 0.0,
                    max: 128.0,
                }
            };
            return Err(Error::new(Field::GlShininess, None, s, problem));
        }
        let rgb = |c: [T; 4]| Spectrum::from([c[0], c[1], c[2]]);
        let m = Material::new(
            rgb(self.ambient),
            rgb(self.diffuse),
            rgb(self.specular),
            self.shininess,
        )
        .map_err(|e| {
            e.renamed(Field::MaterialAmbient, Field::GlMaterialAmbient)
                .renamed(Field::MaterialDiffuse, Field::GlMaterialDiffuse)
                .renamed(Field::MaterialSpecular, Field::GlMaterialSpecular)
        })?
        .with_emission(rgb(self.emission))
        .map_err(|e| e.renamed(Field::MaterialEmission, Field::GlMaterialEmission))?;
        Ok(m.with_specular_model(Specular::BlinnPhong))
    }

    /// The lit colour's alpha: `GL_DIFFUSE`'s (GL 2.1 §2.14.1), which phong does not shade.
    #[must_use]
    pub fn alpha(&self) -> T {
        self.diffuse[3]
    }
}

/// GL's `GL_LIGHT_MODEL_COLOR_CONTROL`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ColorControl {
    /// `GL_SINGLE_COLOR` (GL's default): the whole light in the primary colour.
    #[default]
    SingleColor,
    /// `GL_SEPARATE_SPECULAR_COLOR`: the specular light in the secondary colour (decision 21).
    SeparateSpecularColor,
}

/// The `glLightModel*` parameters; [`Default`] is GL's initial light model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel<T> {
    /// `GL_LIGHT_MODEL_AMBIENT` (`a_cs`), RGBA; default `(0.2, 0.2, 0.2, 1)`.
    pub ambient: [T; 4],
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER` (`v_bs`); default `false` (the viewer at infinity along
    /// `+z`).
    pub local_viewer: bool,
    /// `GL_LIGHT_MODEL_TWO_SIDE` (`t_bs`); default `false`: read by
    /// [`shade_sided`](LightModel::shade_sided).
    pub two_side: bool,
    /// `GL_LIGHT_MODEL_COLOR_CONTROL`; default [`ColorControl::SingleColor`].
    pub color_control: ColorControl,
}

/// GL's initial light model.
impl<T: Real> Default for LightModel<T> {
    fn default() -> Self {
        let g = T::from_f64(0.2);
        Self {
            ambient: [g, g, g, T::ONE],
            local_viewer: false,
            two_side: false,
            color_control: ColorControl::SingleColor,
        }
    }
}

impl<T: Real> LightModel<T> {
    /// The scene's ambient light `I_a` = `a_cs` (RGB), for [`Scene::new`](crate::Scene::new).
    ///
    /// # Errors
    /// A band not finite, negative or too large ([`Field::GlLightModelAmbient`]).
    pub fn scene_ambient(&self) -> Result<Spectrum<T, 3>, Error> {
        let [r, g, b, _] = self.ambient;
        crate::model::error::check_spectrum(Field::GlLightModelAmbient, Spectrum::from([r, g, b]))
    }

    /// The viewer of `GL_LIGHT_MODEL_LOCAL_VIEWER`: the eye at the origin of eye coordinates,
    /// or at infinity along `+z` ([`Viewer::GL_INFINITE`]).
    #[must_use]
    pub fn viewer(&self) -> Viewer<T> {
        if self.local_viewer {
            Viewer::Local(Vec3::ZERO)
        } else {
            Viewer::Infinite(Vec3::Z)
        }
    }

    /// A vertex's colours as GL's lighting gives them: the primary and the secondary colour,
    /// each clamped to `[0, 1]` per band ([`Separate::saturate`]); under `GL_SINGLE_COLOR` the
    /// whole light is primary ([`Shader::shade`]) and the secondary colour 0, under
    /// `GL_SEPARATE_SPECULAR_COLOR` the two parts of [`Shader::shade_separate`]. `point` and
    /// `normal` are the vertex's in eye coordinates; `shader` binds the material of
    /// [`MaterialParams::material`] in a scene of [`LightParams::light`]s with
    /// [`scene_ambient`](Self::scene_ambient).
    #[must_use]
    pub fn shade<P: Power<T>, R: Normalizer<T>, E: Selection>(
        &self,
        shader: &Shader<'_, T, 3, P, R, E>,
        point: Vec3<T>,
        normal: Vec3<T>,
    ) -> Separate<T, 3> {
        self.colors(shader, point, normal)
    }

    /// A vertex's colours on the side `side` of a surface with a front and a back material
    /// ([`TwoSided`], decision 23): with `two_side` set, as GL's two-sided lighting gives them
    /// (the back material and `−n` for a back face); without it GL lights both sides with the
    /// front material and `n` (the back material is not read). Clamped as
    /// [`shade`](Self::shade).
    ///
    /// ```
    /// use phong::gl::{LightModel, LightParams, MaterialParams};
    /// use phong::{Scene, Side, Vec3};
    /// // GL_LIGHT0 towards +z, looking at the back of a surface whose normal is −z.
    /// let lights = [LightParams::light0().light()?];
    /// let model = LightModel { two_side: true, ..LightModel::default() };
    /// let scene = Scene::new(model.scene_ambient()?, &lights)?;
    /// let front = MaterialParams::default().material()?;
    /// let back = MaterialParams { diffuse: [0.0, 0.5, 0.0, 1.0], ..MaterialParams::default() }.material()?;
    /// let sides = scene.two_sided(&front, &back);
    /// let c = model.shade_sided(&sides, Side::Back, Vec3::ZERO, -Vec3::Z);
    /// assert_eq!(c.primary[1], 0.2 * 0.2 + 0.5); // the back's a_cm·a_cs + d_cm·d_cl·(−n·VP)
    /// let one_sided = LightModel { two_side: false, ..model }.shade_sided(&sides, Side::Back, Vec3::ZERO, -Vec3::Z);
    /// assert_eq!(one_sided.primary[1], 0.2_f32 * 0.2); // the front material, n facing away
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[must_use]
    pub fn shade_sided<P: Power<T>, R: Normalizer<T>, E: Selection>(
        &self,
        sides: &TwoSided<'_, T, 3, P, R, E>,
        side: Side,
        point: Vec3<T>,
        normal: Vec3<T>,
    ) -> Separate<T, 3> {
        match (self.two_side, side) {
            (true, Side::Back) => self.colors(sides.back(), point, -normal),
            _ => self.colors(sides.front(), point, normal),
        }
    }

    /// GL's colours from one binding, clamped.
    fn colors<P: Power<T>, R: Normalizer<T>, E: Selection>(
        &self,
        shader: &Shader<'_, T, 3, P, R, E>,
        point: Vec3<T>,
        normal: Vec3<T>,
    ) -> Separate<T, 3> {
        let parts = match self.color_control {
            ColorControl::SingleColor => Separate {
                primary: shader.shade(point, normal, self.viewer()),
                secondary: Spectrum::ZERO,
            },
            ColorControl::SeparateSpecularColor => {
                shader.shade_separate(point, normal, self.viewer())
            }
        };
        parts.saturate()
    }
}
