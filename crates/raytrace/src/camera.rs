//! The pinhole camera (thesis §3.2.2: rays from the eye through the view plane). The view plane is
//! given by a vertical field of view or, as in the thesis' settings ("Ray Tracer viewplane size"),
//! by its width and height at unit distance from the eye. Pixel `(x, y)` counts from the top left.
//!
//! Written up in `docs/rendering.md` §2.

use glam::Vec3;
use liquidsim_scene::Camera as CameraConfig;

use crate::RenderError;
use crate::geometry::Ray;

/// A pinhole camera prepared for an image of a given size.
#[derive(Debug, Clone, Copy)]
pub struct Camera {
    pub(crate) origin: Vec3,
    pub(crate) forward: Vec3,
    /// Image-right vector scaled to half the view plane width at unit distance.
    pub(crate) right: Vec3,
    /// Image-up vector scaled to half the view plane height at unit distance.
    pub(crate) up: Vec3,
    pub(crate) inv_width: f32,
    pub(crate) inv_height: f32,
}

impl Camera {
    /// The camera of the scene for a `width` × `height` image.
    pub fn new(cfg: &CameraConfig, width: u32, height: u32) -> Result<Camera, RenderError> {
        let forward = (cfg.target - cfg.position).normalize_or_zero();
        let right = forward.cross(cfg.up).normalize_or_zero();
        if forward == Vec3::ZERO || right == Vec3::ZERO || width == 0 || height == 0 {
            if width == 0 || height == 0 {
                return Err(RenderError::EmptyImage { width, height });
            }
            return Err(RenderError::NoView {
                position: cfg.position,
                target: cfg.target,
                up: cfg.up,
            });
        }
        let up = right.cross(forward);
        let aspect = width as f32 / height as f32;
        let (half_w, half_h) = match cfg.view_plane {
            Some([w, h]) => (0.5 * w, 0.5 * h),
            None => {
                let half_h = (0.5 * cfg.fov_y.to_radians()).tan();
                (half_h * aspect, half_h)
            }
        };
        if !(half_w > 0.0 && half_h > 0.0 && half_w.is_finite() && half_h.is_finite()) {
            return Err(RenderError::NoImagePlane {
                fov_y: cfg.fov_y,
                view_plane: cfg.view_plane,
            });
        }
        Ok(Camera {
            origin: cfg.position,
            forward,
            right: right * half_w,
            up: up * half_h,
            inv_width: 1.0 / width as f32,
            inv_height: 1.0 / height as f32,
        })
    }

    /// The angle a pixel's height subtends at the eye (radians, small-angle): a pixel covers
    /// about this times the distance on a surface facing the camera.
    pub(crate) fn pixel_angle(&self) -> f32 {
        2.0 * self.up.length() * self.inv_height
    }

    /// The primary ray through the image point `(px, py)` in pixel units (continuous).
    #[inline]
    pub fn ray(&self, px: f32, py: f32) -> Ray {
        let sx = 2.0 * px * self.inv_width - 1.0;
        let sy = 1.0 - 2.0 * py * self.inv_height;
        let d = (self.forward + sx * self.right + sy * self.up).normalize();
        Ray::new(self.origin, d)
    }

    /// Eye position.
    pub fn origin(&self) -> Vec3 {
        self.origin
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_and_corner_rays() {
        let cfg = CameraConfig {
            position: Vec3::ZERO,
            target: -Vec3::Z,
            up: Vec3::Y,
            fov_y: 90.0,
            view_plane: None,
        };
        let cam = Camera::new(&cfg, 200, 100).unwrap();
        let c = cam.ray(100.0, 50.0);
        assert!((c.dir - -Vec3::Z).length() < 1e-6);
        let tl = cam.ray(0.0, 0.0);
        // Top left: x = -aspect·tan(45°) = -2, y = +1 at unit distance.
        let expect = Vec3::new(-2.0, 1.0, -1.0).normalize();
        assert!((tl.dir - expect).length() < 1e-5, "{:?}", tl.dir);
        let vp = CameraConfig {
            view_plane: Some([4.0, 2.0]),
            ..cfg
        };
        let cam2 = Camera::new(&vp, 200, 100).unwrap();
        assert!((cam2.ray(0.0, 0.0).dir - expect).length() < 1e-5);
        let parallel = CameraConfig {
            up: -Vec3::Z,
            ..cfg
        };
        assert!(matches!(
            Camera::new(&parallel, 10, 10),
            Err(RenderError::NoView { up, .. }) if up == -Vec3::Z
        ));
    }
}
