//! The walker's Box2D world: the only code that talks to `wrapped2d`.
//!
//! It builds bodies, fixtures and joints exactly as `bipedal_walker.py` does, in the same
//! creation order (Box2D's contact and island order, and so its last bits, depend on it),
//! and exposes the few reads the env needs as f32 values.

use super::terrain::{BipedalScenario, TerrainBody, FRICTION, SCALE, TERRAIN_HEIGHT, TERRAIN_STEP};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use wrapped2d::b2;
use wrapped2d::dynamics::joints::UnknownJoint;
use wrapped2d::dynamics::world::callbacks::ContactAccess;
use wrapped2d::user_data::NoUserData;

/// Simulation steps per second (the env's `FPS`).
pub const FPS: f64 = 50.0;
const MOTORS_TORQUE: f64 = 80.0;
const LIDAR_RANGE: f64 = 160.0 / SCALE;
const LEG_DOWN: f64 = -8.0 / SCALE;
const LEG_W: f64 = 8.0 / SCALE;
const LEG_H: f64 = 34.0 / SCALE;
const HULL_POLY: [(f64, f64); 5] = [(-30., 9.), (6., 9.), (34., 1.), (34., -8.), (-30., -8.)];
/// Velocity and position iterations of `world.Step(1/FPS, 6*30, 2*30)`.
const VELOCITY_ITERATIONS: i32 = 6 * 30;
const POSITION_ITERATIONS: i32 = 2 * 30;
/// The walker's parts are in category 0x20 and collide with the ground (0x1) only.
const WALKER_CATEGORY: u16 = 0x0020;
const GROUND_CATEGORY: u16 = 0x0001;

/// No custom user data: wrapped2d reads a body's handle back from its user data as
/// `InternalUserData<_, ()>`, a non-`repr(C)` struct, so a non-unit payload would shift
/// the handle inside ray-cast and contact callbacks. Bodies are told apart by handle.
type Tags = NoUserData;

/// The flags `ContactDetector` sets; shared between the listener (owned by the world)
/// and the walker. Atomics only so the walker stays `Send`; nothing runs concurrently.
#[derive(Default)]
struct Flags {
    game_over: AtomicBool,
    ground_contact: [AtomicBool; 2],
}

/// Gymnasium's `ContactDetector`.
struct ContactDetector {
    flags: Arc<Flags>,
    hull: b2::BodyHandle,
    /// `legs[1]` and `legs[3]`.
    lower: [b2::BodyHandle; 2],
}

impl ContactDetector {
    fn bodies(c: &ContactAccess<Tags>) -> [b2::BodyHandle; 2] {
        [c.body_a.handle(), c.body_b.handle()]
    }
}

impl b2::ContactListener<Tags> for ContactDetector {
    fn begin_contact(&mut self, c: ContactAccess<Tags>) {
        let bodies = Self::bodies(&c);
        if bodies.contains(&self.hull) {
            self.flags.game_over.store(true, Ordering::Relaxed);
        }
        for (leg, flag) in self.lower.iter().zip(&self.flags.ground_contact) {
            if bodies.contains(leg) {
                flag.store(true, Ordering::Relaxed);
            }
        }
    }

    // The flag is the last event, not a count of touching contacts (as in Gymnasium).
    fn end_contact(&mut self, c: ContactAccess<Tags>) {
        let bodies = Self::bodies(&c);
        for (leg, flag) in self.lower.iter().zip(&self.flags.ground_contact) {
            if bodies.contains(leg) {
                flag.store(false, Ordering::Relaxed);
            }
        }
    }
}

/// Origin position, angle, centre-of-mass velocity and angular velocity (f32 widened).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyState {
    /// `body.position` (the body origin, not the centre of mass).
    pub position: [f64; 2],
    /// `body.angle`.
    pub angle: f64,
    /// `body.linearVelocity` (of the centre of mass).
    pub linear_velocity: [f64; 2],
    /// `body.angularVelocity`.
    pub angular_velocity: f64,
}

/// Mass properties of a dynamic body, as Box2D computed them from its fixture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProps {
    /// Mass.
    pub mass: f64,
    /// Rotational inertia about the body origin.
    pub inertia: f64,
    /// Centre of mass in body coordinates.
    pub local_center: [f64; 2],
}

/// One episode's Box2D world with the walker in it.
pub(crate) struct Walker {
    world: b2::World<Tags>,
    terrain: Vec<b2::BodyHandle>,
    hull: b2::BodyHandle,
    /// `env.legs`: upper(-1), lower(-1), upper(+1), lower(+1).
    legs: [b2::BodyHandle; 4],
    /// `env.joints`: hip(-1), knee(-1), hip(+1), knee(+1).
    joints: [b2::JointHandle; 4],
    flags: Arc<Flags>,
}

/// Box2D fills two globals lazily: the block allocator's size table (in the first world's
/// allocator) and the contact-type table (at the first contact). Parallel jobs create
/// their first worlds at the same time, so both are filled here, once, before any world
/// a job uses: `Once` makes the writes happen-before every later `Walker::new` on any
/// thread, which then only reads them. (Walker itself is not `Send`: each job makes its
/// envs on its own thread.)
fn init_box2d_globals() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let mut world = b2::World::<Tags>::new(&v2(0.0, -10.0));
        let ground = world.create_body(&b2::BodyDef::new());
        world
            .body_mut(ground)
            .create_fast_fixture(&b2::PolygonShape::new_box(5.0, 0.5), 0.0);
        let def = b2::BodyDef {
            body_type: b2::BodyType::Dynamic,
            position: v2(0.0, 0.6),
            ..b2::BodyDef::new()
        };
        let ball = world.create_body(&def);
        world
            .body_mut(ball)
            .create_fast_fixture(&b2::CircleShape::new_with(v2(0.0, 0.0), 0.5), 1.0);
        // Overlapping fixtures: the step creates a contact, and with it the table.
        world.step(1.0 / 60.0, 6, 2);
        assert!(
            world.contacts().count() > 0,
            "Box2D initialisation world made no contact"
        );
    });
}

fn v2(x: f64, y: f64) -> b2::Vec2 {
    b2::Vec2 {
        x: x as f32,
        y: y as f32,
    }
}

fn widen(v: &b2::Vec2) -> [f64; 2] {
    [f64::from(v.x), f64::from(v.y)]
}

/// pybox2d's `revoluteJointDef(bodyA=..., bodyB=...)` without a `referenceAngle` kwarg
/// sets it to `bodyB.angle - bodyA.angle` (in Python floats, then f32), so the hips start
/// at a joint angle of 0 although the legs are tilted by +-0.05 rad.
fn reference_angle(world: &b2::World<Tags>, a: b2::BodyHandle, b: b2::BodyHandle) -> f32 {
    let angle = |h| f64::from(world.body(h).angle());
    (angle(b) - angle(a)) as f32
}

/// A walker fixture: in the walker's category, colliding with the ground only.
fn walker_fixture(density: f32, friction: f32) -> b2::FixtureDef {
    let mut fd = b2::FixtureDef {
        density,
        friction,
        restitution: 0.0,
        ..b2::FixtureDef::new()
    };
    fd.filter.category_bits = WALKER_CATEGORY;
    fd.filter.mask_bits = GROUND_CATEGORY;
    fd
}

fn dynamic(x: f64, y: f64, angle: f64) -> b2::BodyDef {
    b2::BodyDef {
        body_type: b2::BodyType::Dynamic,
        position: v2(x, y),
        angle: angle as f32,
        ..b2::BodyDef::new()
    }
}

/// The static terrain bodies, one fixture each, in the scenario's (creation) order.
fn build_terrain(world: &mut b2::World<Tags>, scenario: &BipedalScenario) -> Vec<b2::BodyHandle> {
    let mut terrain = Vec::with_capacity(scenario.terrain.len());
    for body in &scenario.terrain {
        let h = world.create_body(&b2::BodyDef::new());
        let mut fd = b2::FixtureDef {
            friction: FRICTION as f32,
            ..b2::FixtureDef::new()
        };
        fd.filter.category_bits = GROUND_CATEGORY;
        let mut b = world.body_mut(h);
        match body {
            TerrainBody::Polygon(p) => {
                let pts = p.map(|[x, y]| v2(x, y));
                b.create_fixture(&b2::PolygonShape::new_with(&pts), &mut fd);
            }
            TerrainBody::Edge([a, c]) => {
                let shape = b2::EdgeShape::new_with(&v2(a[0], a[1]), &v2(c[0], c[1]));
                b.create_fixture(&shape, &mut fd);
            }
        }
        drop(b);
        terrain.push(h);
    }
    terrain
}

/// The hull at `(x, y)`, pushed once by `force`.
fn build_hull(world: &mut b2::World<Tags>, x: f64, y: f64, force: [f64; 2]) -> b2::BodyHandle {
    let hull = world.create_body(&dynamic(x, y, 0.0));
    let pts = HULL_POLY.map(|(x, y)| v2(x / SCALE, y / SCALE));
    let mut b = world.body_mut(hull);
    b.create_fixture(
        &b2::PolygonShape::new_with(&pts),
        &mut walker_fixture(5.0, 0.1),
    );
    // Applied before the legs exist; only reset's Step sees it (auto-clear).
    b.apply_force_to_center(&v2(force[0], force[1]), true);
    hull
}

/// Leg `i` (-1 or +1) hanging from the hull at `(x, y)`: upper leg, hip, lower leg, knee,
/// in that creation order. Returns `[upper, lower]` and `[hip, knee]`.
fn build_leg(
    world: &mut b2::World<Tags>,
    hull: b2::BodyHandle,
    (x, y): (f64, f64),
    i: f64,
) -> ([b2::BodyHandle; 2], [b2::JointHandle; 2]) {
    // Placed with -LEG_DOWN but anchored with +LEG_DOWN (Gymnasium's quirk): the
    // first Step pulls the hip together.
    let upper = world.create_body(&dynamic(x, y - LEG_H / 2.0 - LEG_DOWN, i * 0.05));
    world.body_mut(upper).create_fixture(
        &b2::PolygonShape::new_box((LEG_W / 2.0) as f32, (LEG_H / 2.0) as f32),
        &mut walker_fixture(1.0, 0.2),
    );
    let hip = b2::RevoluteJointDef {
        reference_angle: reference_angle(world, hull, upper),
        local_anchor_a: v2(0.0, LEG_DOWN),
        local_anchor_b: v2(0.0, LEG_H / 2.0),
        enable_motor: true,
        enable_limit: true,
        max_motor_torque: MOTORS_TORQUE as f32,
        motor_speed: i as f32,
        lower_angle: -0.8,
        upper_angle: 1.1,
        ..b2::RevoluteJointDef::new(hull, upper)
    };
    let hip = world.create_joint(&hip);

    let lower = world.create_body(&dynamic(x, y - LEG_H * 3.0 / 2.0 - LEG_DOWN, i * 0.05));
    world.body_mut(lower).create_fixture(
        &b2::PolygonShape::new_box((0.8 * LEG_W / 2.0) as f32, (LEG_H / 2.0) as f32),
        &mut walker_fixture(1.0, 0.2),
    );
    let knee = b2::RevoluteJointDef {
        reference_angle: reference_angle(world, upper, lower),
        local_anchor_a: v2(0.0, -LEG_H / 2.0),
        local_anchor_b: v2(0.0, LEG_H / 2.0),
        enable_motor: true,
        enable_limit: true,
        max_motor_torque: MOTORS_TORQUE as f32,
        motor_speed: 1.0,
        lower_angle: -1.6,
        upper_angle: -0.1,
        ..b2::RevoluteJointDef::new(upper, lower)
    };
    ([upper, lower], [hip, world.create_joint(&knee)])
}

impl Walker {
    /// Builds the world of `bipedal_walker.py`'s `reset()` up to (not including) its
    /// `step([0, 0, 0, 0])`: terrain, hull, then each leg, in Gymnasium's creation order.
    pub fn new(scenario: &BipedalScenario) -> Walker {
        init_box2d_globals();
        let mut world = b2::World::<Tags>::new(&v2(0.0, -10.0));
        let terrain = build_terrain(&mut world, scenario);
        let init_x = TERRAIN_STEP * super::terrain::TERRAIN_STARTPAD as f64 / 2.0;
        let init_y = TERRAIN_HEIGHT + 2.0 * LEG_H;
        let hull = build_hull(&mut world, init_x, init_y, scenario.hull_force);
        let ([l0, l1], [j0, j1]) = build_leg(&mut world, hull, (init_x, init_y), -1.0);
        let ([l2, l3], [j2, j3]) = build_leg(&mut world, hull, (init_x, init_y), 1.0);
        // Gymnasium installs the listener before making the bodies; Box2D calls it only
        // from Step, so installing it now (when the handles exist) is the same.
        let flags = Arc::new(Flags::default());
        world.set_contact_listener(Box::new(ContactDetector {
            flags: flags.clone(),
            hull,
            lower: [l1, l3],
        }));
        Walker {
            world,
            terrain,
            hull,
            legs: [l0, l1, l2, l3],
            joints: [j0, j1, j2, j3],
            flags,
        }
    }

    /// Sets joint k's motor speed and torque limit (f64 in, rounded to f32 as pybox2d does).
    pub fn set_motor(&mut self, k: usize, speed: f64, max_torque: f64) {
        let mut j = self.world.joint_mut(self.joints[k]);
        if let UnknownJoint::Revolute(ref mut r) = **j {
            r.set_motor_speed(speed as f32);
            r.set_max_motor_torque(max_torque as f32);
        }
    }

    /// One `world.Step(1/FPS, 180, 60)`.
    pub fn step(&mut self) {
        self.world
            .step((1.0 / FPS) as f32, VELOCITY_ITERATIONS, POSITION_ITERATIONS);
    }

    /// The 10 lidar fractions (closest ground hit along each world-frame ray, or 1).
    pub fn lidar(&self, out: &mut [f64; 10]) {
        let p1 = *self.world.body(self.hull).position();
        let world = &self.world;
        for (i, o) in out.iter_mut().enumerate() {
            let a = 1.5 * i as f64 / 10.0;
            // The end point is computed in f64 from the f32 position, then rounded.
            let p2 = v2(
                f64::from(p1.x) + a.sin() * LIDAR_RANGE,
                f64::from(p1.y) - a.cos() * LIDAR_RANGE,
            );
            let mut fraction = 1.0_f32;
            let mut report = |body: b2::BodyHandle,
                              fixture: b2::FixtureHandle,
                              _p: &b2::Vec2,
                              _n: &b2::Vec2,
                              f: f32|
             -> f32 {
                let category = world
                    .body(body)
                    .fixture(fixture)
                    .filter_data()
                    .category_bits;
                if category & GROUND_CATEGORY == 0 {
                    return -1.0; // skip the walker's own parts, keep searching
                }
                fraction = f;
                f // clip the ray: later reports are closer
            };
            world.ray_cast(&mut report, &p1, &p2);
            *o = f64::from(fraction);
        }
    }

    fn body_state(&self, h: b2::BodyHandle) -> BodyState {
        let b = self.world.body(h);
        BodyState {
            position: widen(b.position()),
            angle: f64::from(b.angle()),
            linear_velocity: widen(b.linear_velocity()),
            angular_velocity: f64::from(b.angular_velocity()),
        }
    }

    /// The outlines of the hull and of the legs (`env.legs` order) in world coordinates,
    /// from the bodies' transforms, as Gymnasium's `render` draws the fixtures.
    pub fn outlines(&self) -> ([[f64; 2]; 5], [[[f64; 2]; 4]; 4]) {
        let place = |s: &BodyState, local: (f64, f64)| {
            let (sin, cos) = s.angle.sin_cos();
            [
                s.position[0] + cos * local.0 - sin * local.1,
                s.position[1] + sin * local.0 + cos * local.1,
            ]
        };
        let hull = self.hull();
        let hull_poly = HULL_POLY.map(|(x, y)| place(&hull, (x / SCALE, y / SCALE)));
        let legs = self.legs();
        let leg_poly = std::array::from_fn(|k| {
            // Upper legs are LEG_W wide, lower legs 0.8 LEG_W (k = 1, 3).
            let hw = if k % 2 == 0 {
                LEG_W / 2.0
            } else {
                0.8 * LEG_W / 2.0
            };
            let hh = LEG_H / 2.0;
            [(-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh)].map(|v| place(&legs[k], v))
        });
        (hull_poly, leg_poly)
    }

    /// The hull's state.
    pub fn hull(&self) -> BodyState {
        self.body_state(self.hull)
    }

    /// The legs' states in `env.legs` order.
    pub fn legs(&self) -> [BodyState; 4] {
        self.legs.map(|h| self.body_state(h))
    }

    /// `[GetJointAngle, GetJointSpeed]` of the four joints in `env.joints` order.
    pub fn joints(&self) -> [[f64; 2]; 4] {
        self.joints.map(|h| {
            let j = self.world.joint(h);
            match **j {
                UnknownJoint::Revolute(ref r) => {
                    [f64::from(r.joint_angle()), f64::from(r.joint_speed())]
                }
                // Every joint made in `new` is revolute.
                _ => [f64::NAN; 2],
            }
        })
    }

    /// Mass properties of hull and legs (hull first, then `env.legs` order).
    pub fn mass_props(&self) -> [MassProps; 5] {
        [
            self.hull,
            self.legs[0],
            self.legs[1],
            self.legs[2],
            self.legs[3],
        ]
        .map(|h| {
            let b = self.world.body(h);
            MassProps {
                mass: f64::from(b.mass()),
                inertia: f64::from(b.inertia()),
                local_center: widen(b.local_center()),
            }
        })
    }

    /// The vertices Box2D stored for terrain body `k` (after `b2PolygonShape::Set`).
    pub fn terrain_vertices(&self, k: usize) -> Vec<[f64; 2]> {
        let b = self.world.body(self.terrain[k]);
        let mut out = Vec::new();
        for (_, f) in b.fixtures() {
            let f = f.borrow();
            let shape = f.shape();
            match &*shape {
                b2::UnknownShape::Polygon(p) => {
                    for v in 0..p.vertex_count() {
                        out.push(widen(p.vertex(v)));
                    }
                }
                b2::UnknownShape::Edge(e) => {
                    out.push(widen(&e.v1()));
                    out.push(widen(&e.v2()));
                }
                _ => {}
            }
        }
        out
    }

    /// Whether the hull has touched the ground this episode.
    pub fn game_over(&self) -> bool {
        self.flags.game_over.load(Ordering::Relaxed)
    }

    /// `legs[1].ground_contact` (k = 0) or `legs[3].ground_contact` (k = 1).
    pub fn ground_contact(&self, k: usize) -> bool {
        self.flags.ground_contact[k].load(Ordering::Relaxed)
    }
}
