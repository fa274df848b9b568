//! The rapier scene: a dynamic fuselage body with three ball colliders (the wheels) on a kinematic,
//! position-based deck body.
//!
//! - Rigid undercarriage (types without oleo parameters): the wheels are massless colliders on the fuselage, which
//!   carries the URDF's mass properties exactly (`additional_mass_properties`; the colliders have density 0).
//! - Oleos (types with oleo parameters): each wheel is its own body on a sprung prismatic strut; see
//!   [`crate::undercarriage`]. Together the bodies have the type's mass properties.
//! - The deck is a box whose top face is the deck frame's z = 0 plane; it is moved with
//!   `set_next_kinematic_position` before every step to the pose at the end of that step, so the contacts see the
//!   deck's velocity (teleporting it would not).
//! - Or, with [`SolverSettings::deck_frame`], rapier's frame is the deck frame: the deck is a fixed body and every
//!   dynamic body carries gravity and the fictitious loads of [`crate::deck_frame`], averaged over the step. The
//!   API is the same (world poses and forces in, world poses and deck-frame wheel readings out).
//! - Friction: both colliders carry μ with the `Min` combine rule, so the μ that acts is exactly the scenario's.
//!   During the first `frictionless_settle_steps` steps μ is 0, so that the normal impulses are warm before
//!   friction acts (see [`SolverSettings`]); slip is measured from the end of those steps.
//! - The deck is a body of its shape (`Helideck`: circle, octagon or square, with a safety net), and the
//!   helicopter carries its airframe's collision shapes; the net and the airframe take part only after the first
//!   onset ([`Scene::enable_outcome_geometry`]).
//! - Tyres (types with tyre parameters): the wheels stand on [`crate::tyre`]'s law, explicit forces on their
//!   bodies, and their spheres meet only the net's lip in rapier (collision groups); the rigid wheels stand on
//!   rapier's contacts.
//! - External forces are reset every step (rapier keeps them across steps otherwise) and applied at their world
//!   points.

use crate::convert::{
    iso_from_rapier, iso_to_rapier, rot_from_rapier, vec_from_rapier, vec_to_rapier,
};
use crate::deck_frame::DeckFrameField;
use crate::readout::{StepReadout, WheelReading};
use crate::settings::SolverSettings;
use crate::tyre::{TyreContact, TyreForce};
use helistab_models::{
    BodyCollider, DeckRegion, DeckState, HelicopterModel, Helideck, HelideckShape, Placement,
    ShapeDef,
};
use nalgebra::{Isometry3, Matrix3, Point3, UnitQuaternion, Vector2, Vector3};
use rapier3d_f64::prelude::*;
use rapier3d_f64::utils::OrthonormalBasis;

/// Half the thickness of the deck's colliders, m. Their top faces are the deck surface.
const DECK_HALF_THICKNESS_M: f64 = 0.5;
/// Width of the safety net's lip, m.
const NET_LIP_WIDTH_M: f64 = 0.1;

/// Collision groups: a tyred wheel's sphere meets the net's lip only (the tyre law carries it on the surface).
const SURFACE: Group = Group::GROUP_1;
const LIP: Group = Group::GROUP_2;
const TYRED_WHEEL: Group = Group::GROUP_3;

/// A force applied at a point, world frame (N at m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointForceWorld {
    pub force_world: Vector3<f64>,
    pub p_world: Vector3<f64>,
}

/// The simulated world.
pub struct Scene {
    params: IntegrationParameters,
    gravity: Vector,
    pipeline: PhysicsPipeline,
    islands: IslandManager,
    broad_phase: DefaultBroadPhase,
    narrow_phase: NarrowPhase,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    impulse_joints: ImpulseJointSet,
    multibody_joints: MultibodyJointSet,
    soft_bodies: SoftBodySet,
    ccd_solver: CCDSolver,
    heli: RigidBodyHandle,
    deck: RigidBodyHandle,
    /// The deck's top and its safety net's pieces.
    deck_colliders: Vec<ColliderHandle>,
    wheel_colliders: [ColliderHandle; 3],
    /// The airframe's shapes (not the wheels).
    body_colliders: Vec<ColliderHandle>,
    /// The body each wheel's sphere belongs to (the fuselage, or the wheel's own body on an oleo strut) and the
    /// sphere's centre in that body's frame.
    wheel_bodies: [RigidBodyHandle; 3],
    wheel_centres_local: [Vector3<f64>; 3],
    wheel_radii: [f64; 3],
    /// Contact points at the start, deck frame (for slip).
    p_contact0_deck: [Vector3<f64>; 3],
    /// The tyres on the deck (types with tyre parameters), and what they did over the last step.
    tyres: Option<[TyreContact; 3]>,
    /// The oleo struts (types with oleo parameters): each wheel's joint and its oleo.
    struts: Option<[(StrutJoint, helistab_models::Oleo); 3]>,
    tyre_forces: [TyreForce; 3],
    /// The wheels' contact points, body frame (origin N).
    wheel_contacts_body: [Vector3<f64>; 3],
    helideck: Helideck,
    /// Friction coefficient of the wheel contacts.
    mu: f64,
    /// rapier's frame is the deck frame ([`SolverSettings::deck_frame`]).
    deck_frame: bool,
    /// The deck's state at the end of the last step (at the start before the first), and the deck-frame field it
    /// makes (used in the deck frame only).
    deck_now: DeckState,
    field_now: DeckFrameField,
    g_world: Vector3<f64>,
    /// The dynamic bodies: the fuselage first, then the oleo wheels.
    riders: Vec<Rider>,
    settle_steps: u32,
    step: u64,
    t: f64,
}

impl Scene {
    /// Builds the scene with the helicopter at `placement` on the deck in state `deck0`, riding with it (its
    /// initial velocity is the deck's at its CoG), friction coefficient `mu`, gravity `g_world`.
    pub fn new(
        model: &HelicopterModel,
        helideck: &Helideck,
        placement: &Placement,
        deck0: &DeckState,
        mu: f64,
        settings: &SolverSettings,
        g_world: Vector3<f64>,
    ) -> Scene {
        let mut params = IntegrationParameters {
            dt: settings.dt,
            num_solver_iterations: settings.num_solver_iterations.max(1),
            contact_recycling: settings.contact_recycling,
            friction_in_bias_pass: settings.friction_in_bias_pass,
            friction_model: if settings.coulomb_friction {
                FrictionModel::Coulomb
            } else {
                FrictionModel::Simplified
            },
            ..IntegrationParameters::default()
        };
        if let Some(c) = settings.contact_softness {
            let spring = SpringCoefficients::new(c.natural_frequency_hz, c.damping_ratio);
            params.contact_softness = spring;
            params.static_contact_softness = spring;
        }

        if model.oleos.is_some() {
            // rapier's contact softness is relative to the bodies' masses: a wheel body of 1 % of the helicopter's
            // mass pressed by a third of its weight would sink ≈ 1 cm at the default 60 Hz. Raising the frequency by
            // √(1/UNSPRUNG_FRACTION) gives the wheel contact the stiffness the rigid-wheel scene has.
            let k = (1.0 / crate::undercarriage::UNSPRUNG_FRACTION).sqrt();
            params.static_contact_softness.natural_frequency *= k;
            params.contact_softness.natural_frequency *= k;
        }
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();

        // In rapier's frame ("frame": the world, or the deck itself with `deck_frame`): the deck's pose, and the
        // velocity of its origin and its angular velocity, which the helicopter starts with (riding).
        let deck_frame = settings.deck_frame;
        let (iso_frame_deck0, v_o_frame, w_frame) = if deck_frame {
            (Isometry3::identity(), Vector3::zeros(), Vector3::zeros())
        } else {
            (deck0.iso_world_deck, deck0.v_o_world, deck0.w_deck_world)
        };
        let deck = bodies.insert(if deck_frame {
            RigidBodyBuilder::fixed()
        } else {
            RigidBodyBuilder::kinematic_position_based().pose(iso_to_rapier(&iso_frame_deck0))
        });
        let deck_material = |b: ColliderBuilder| {
            b.friction(mu)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0)
        };
        let mut deck_pieces = deck_shapes(helideck).into_iter();
        // The net's pieces and the airframe's shapes join the scene only once the harness says an onset has come
        // ([`Scene::enable_outcome_geometry`]): before it the helicopter stands on its wheels, and the mere presence
        // of other collider pairs changes the order in which rapier's solver meets the wheels' contacts, and with it
        // how the statically indeterminate friction is shared among them (docs/rapier-findings.md).
        let (top, _) = deck_pieces.next().expect("a deck has a top");
        let mut deck_colliders = vec![colliders.insert_with_parent(
            deck_material(top).collision_groups(InteractionGroups::new(
                SURFACE,
                Group::ALL,
                InteractionTestMode::And,
            )),
            deck,
            &mut bodies,
        )];
        let tyred = model.tyres.is_some();

        let iso_frame_body = iso_frame_deck0 * placement.iso_deck_body();
        let p_cog_frame = iso_frame_body * Point3::from(model.p_cog_body);
        let p_o_frame = Point3::from(iso_frame_deck0.translation.vector);
        let v_cog_frame = v_o_frame + w_frame.cross(&(p_cog_frame - p_o_frame));
        let split = model.oleos.map(|_| crate::undercarriage::split_mass(model));
        let (mass, p_cog_local, inertia_cog) = match &split {
            None => (model.mass, model.p_cog_body, model.inertia_cog_body),
            Some(s) => (
                s.fuselage_mass,
                s.fuselage_cog_body,
                s.fuselage_inertia_cog_body,
            ),
        };
        let mass_props = MassProperties::with_inertia_matrix(
            vec_to_rapier(&p_cog_local),
            mass,
            rapier3d_f64::math::Matrix::from(inertia_cog),
        );
        let heli = bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(iso_to_rapier(&iso_frame_body))
                .additional_mass_properties(mass_props)
                .linvel(vec_to_rapier(&v_cog_frame))
                .angvel(vec_to_rapier(&w_frame))
                .can_sleep(settings.can_sleep),
        );
        let mut riders = vec![Rider {
            handle: heli,
            mass,
            inertia_local: inertia_cog,
            com_local: p_cog_local,
        }];
        let mut impulse_joints = ImpulseJointSet::new();
        let mut multibody_joints = MultibodyJointSet::new();
        let mut wheel_colliders = [deck_colliders[0]; 3];
        let mut wheel_bodies = [heli; 3];
        let mut wheel_centres_local = [Vector3::zeros(); 3];
        let mut wheel_radii = [0.0; 3];
        let mut strut_joints: [Option<StrutJoint>; 3] = [None; 3];
        let deflections = model
            .oleos
            .map(|o| crate::undercarriage::static_deflections(model, &o, g_world.norm()));
        for (i, w) in model.wheels.iter().enumerate() {
            wheel_radii[i] = w.radius;
            let collider = ColliderBuilder::ball(w.radius)
                .density(0.0)
                .friction(mu)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0)
                .collision_groups(if tyred {
                    InteractionGroups::new(TYRED_WHEEL, LIP, InteractionTestMode::And)
                } else {
                    InteractionGroups::all()
                });
            match (&model.oleos, &split, &deflections) {
                (Some(oleos), Some(split), Some(deflections)) => {
                    let p_frame = iso_frame_body * Point3::from(w.p_centre_body());
                    let v_frame = v_cog_frame + w_frame.cross(&(p_frame - p_cog_frame));
                    let wheel = bodies.insert(
                        RigidBodyBuilder::dynamic()
                            .pose(iso_to_rapier(&Isometry3::from_parts(
                                p_frame.coords.into(),
                                iso_frame_body.rotation,
                            )))
                            .additional_mass_properties(MassProperties::new(
                                Vector::ZERO,
                                split.wheel_mass,
                                Vector::splat(split.wheel_inertia[i]),
                            ))
                            .linvel(vec_to_rapier(&v_frame))
                            .angvel(vec_to_rapier(&w_frame))
                            .can_sleep(settings.can_sleep),
                    );
                    riders.push(Rider {
                        handle: wheel,
                        mass: split.wheel_mass,
                        inertia_local: Matrix3::from_diagonal_element(split.wheel_inertia[i]),
                        com_local: Vector3::zeros(),
                    });
                    let joint = crate::undercarriage::strut_joint(
                        w.p_centre_body(),
                        &oleos[i],
                        deflections[i],
                    );
                    // With tyres the struts are impulse joints: a multibody link pushed by the tyre's explicit
                    // force rocks itself apart (docs/rapier-findings.md).
                    strut_joints[i] = Some(if settings.oleo_multibody && !tyred {
                        multibody_joints
                            .insert(heli, wheel, joint, true)
                            .map(StrutJoint::Multibody)
                            .expect("a wheel joins the fuselage once")
                    } else {
                        StrutJoint::Impulse(impulse_joints.insert(heli, wheel, joint, true))
                    });
                    wheel_bodies[i] = wheel;
                    wheel_colliders[i] = colliders.insert_with_parent(collider, wheel, &mut bodies);
                }
                _ => {
                    wheel_centres_local[i] = w.p_centre_body();
                    wheel_colliders[i] = colliders.insert_with_parent(
                        collider.translation(vec_to_rapier(&w.p_centre_body())),
                        heli,
                        &mut bodies,
                    );
                }
            }
        }
        // The airframe's shapes ride on the fuselage body (on an oleo type too: they are above the struts); they
        // carry no mass (the body has the type's).
        let body_colliders = model
            .body_colliders
            .iter()
            .map(|c| {
                colliders.insert_with_parent(
                    airframe_shape(c)
                        .enabled(false)
                        .density(0.0)
                        .friction(mu)
                        .friction_combine_rule(CoefficientCombineRule::Min)
                        .restitution(0.0),
                    heli,
                    &mut bodies,
                )
            })
            .collect();
        for (piece, lip) in deck_pieces {
            let groups = InteractionGroups::new(
                if lip { LIP } else { SURFACE },
                Group::ALL,
                InteractionTestMode::And,
            );
            deck_colliders.push(colliders.insert_with_parent(
                deck_material(piece).enabled(false).collision_groups(groups),
                deck,
                &mut bodies,
            ));
        }
        let mut scene = Scene {
            params,
            // In the deck frame gravity turns with the deck: it is part of each body's field load.
            gravity: if deck_frame {
                Vector::ZERO
            } else {
                vec_to_rapier(&g_world)
            },
            pipeline: PhysicsPipeline::new(),
            islands: IslandManager::new(),
            broad_phase: DefaultBroadPhase::new(),
            narrow_phase: NarrowPhase::new(),
            bodies,
            colliders,
            impulse_joints,
            multibody_joints,
            soft_bodies: SoftBodySet::new(),
            ccd_solver: CCDSolver::new(),
            heli,
            deck,
            deck_colliders,
            wheel_colliders,
            body_colliders,
            wheel_bodies,
            wheel_centres_local,
            wheel_radii,
            p_contact0_deck: [Vector3::zeros(); 3],
            tyres: None,
            struts: model.oleos.and_then(|o| {
                let [a, b, c] = strut_joints;
                Some([(a?, o[0]), (b?, o[1]), (c?, o[2])])
            }),
            tyre_forces: [TyreForce::default(); 3],
            wheel_contacts_body: model.wheels.each_ref().map(|w| w.p_contact_body),
            helideck: *helideck,
            mu,
            deck_frame,
            deck_now: *deck0,
            field_now: DeckFrameField::new(deck0, &g_world),
            g_world,
            riders,
            settle_steps: settings.frictionless_settle_steps,
            step: 0,
            t: 0.0,
        };
        let centres = scene.wheel_centres_deck();
        for (i, centre) in centres.iter().enumerate() {
            scene.p_contact0_deck[i] = scene.contact_point_deck(i, centre);
        }
        if let Some(tyres) = model.tyres {
            let loads = crate::undercarriage::static_wheel_loads(model, g_world.norm());
            scene.tyres =
                Some([0, 1, 2].map(|i| TyreContact::new(tyres[i], loads[i], &centres[i])));
        }
        scene
    }

    /// Starts the undercarriage in equilibrium with the loads at the start, rather than with the level, still
    /// type's, at the URDF's geometry: each wheel carries its normal reaction `normal_n` (N, N P S); each oleo
    /// strut the same less its wheel's own weight in the normal specific force `a_z` (m/s²), by moving its
    /// spring's free length as the tyres' static deflection moves; and the in-plane resultant `f_h_body` (N) and
    /// yaw moment about N `m_z_n` (N·m) of the applied loads, body frame, are shared as the tyres' lateral
    /// stiffnesses share them (the hubs' rigid in-plane displacement that balances them). A rigid undercarriage
    /// has nothing to preload.
    pub fn preload(&mut self, normal_n: [f64; 3], f_h_body: Vector2<f64>, m_z_n: f64, a_z: f64) {
        self.preload_struts(normal_n, a_z);
        let Some(mut tyres) = self.tyres else {
            return;
        };
        // Σ kᵢ·dᵢ = F_h and Σ rᵢ × kᵢ·dᵢ = M_z for dᵢ = u + θ ẑ × rᵢ: the 3 × 3 stiffness of (u, θ).
        let mut k = Matrix3::zeros();
        for (t, r) in tyres.iter().zip(&self.wheel_contacts_body) {
            let kl = t.tyre.lateral_stiffness;
            let row = [
                Vector3::new(1.0, 0.0, -r.y),
                Vector3::new(0.0, 1.0, r.x),
                Vector3::new(-r.y, r.x, r.x * r.x + r.y * r.y),
            ];
            for (a, v) in row.iter().enumerate() {
                for b in 0..3 {
                    k[(a, b)] += kl * v[b];
                }
            }
        }
        let q = k
            .lu()
            .solve(&Vector3::new(f_h_body.x, f_h_body.y, m_z_n))
            .unwrap_or_default();
        let iso_frame_body = iso_from_rapier(self.bodies[self.heli].position());
        let q_deck_body = (self.iso_frame_deck().inverse() * iso_frame_body).rotation;
        let centres = self.wheel_centres_deck();
        for (i, t) in tyres.iter_mut().enumerate() {
            let r = self.wheel_contacts_body[i];
            let d_body = Vector3::new(q.x - q.z * r.y, q.y + q.z * r.x, 0.0);
            let d_deck = q_deck_body * d_body;
            t.preload(normal_n[i], d_deck.xy(), &centres[i]);
        }
        self.tyres = Some(tyres);
    }

    /// Each strut compressed at the start by what its wheel carries then, over its stiffness (within its travel):
    /// the spring's target and the joint's limits move so that the strut pushes that load at the URDF's geometry.
    fn preload_struts(&mut self, normal_n: [f64; 3], a_z: f64) {
        let Some(struts) = self.struts else {
            return;
        };
        for (i, (joint, oleo)) in struts.iter().enumerate() {
            // The riders are the fuselage, then the three wheels.
            let wheel_mass = self.riders[1 + i].mass;
            let deflection =
                crate::undercarriage::strut_deflection(oleo, normal_n[i], wheel_mass * a_z);
            let data = match *joint {
                StrutJoint::Impulse(h) => self.impulse_joints.get_mut(h, true).map(|j| &mut j.data),
                StrutJoint::Multibody(h) => self
                    .multibody_joints
                    .get_mut(h)
                    .and_then(|(mb, link)| mb.link_mut(link))
                    .map(|l| &mut l.joint.data),
            };
            if let Some(data) = data {
                crate::undercarriage::set_strut(data, oleo, deflection);
            }
        }
    }

    /// Body `h`'s CoG in its own frame (a rider's; the origin otherwise).
    fn com_local_of(&self, h: RigidBodyHandle) -> Vector3<f64> {
        self.riders
            .iter()
            .find(|r| r.handle == h)
            .map_or(Vector3::zeros(), |r| r.com_local)
    }

    /// The tyres' static deflections, m (zeros for rigid wheels).
    pub fn tyre_static_deflections(&self) -> [f64; 3] {
        self.tyres
            .map(|t| t.map(|t| t.static_deflection))
            .unwrap_or([0.0; 3])
    }

    /// Sets the friction coefficient of every wheel contact.
    fn set_friction(&mut self, mu: f64) {
        for h in self
            .wheel_colliders
            .iter()
            .chain(&self.deck_colliders)
            .chain(&self.body_colliders)
        {
            self.colliders[*h].set_friction(mu);
        }
    }

    /// Brings the safety net's pieces and the airframe's shapes into the scene (see [`Scene::new`]): once an
    /// onset has come, a wheel may slide into the net and the fuselage may meet the deck.
    pub fn enable_outcome_geometry(&mut self) {
        for h in self.deck_colliders[1..].iter().chain(&self.body_colliders) {
            self.colliders[*h].set_enabled(true);
        }
    }

    pub fn dt(&self) -> f64 {
        self.params.dt
    }

    /// End time of the last step, s.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Advances one step: the deck moves to `deck_next` (its state at `time() + dt`); `forces` and the pure
    /// moment `torque_world` (N·m) act on the helicopter during the step.
    pub fn step(
        &mut self,
        deck_next: &DeckState,
        forces: &[PointForceWorld],
        torque_world: Vector3<f64>,
    ) -> StepReadout {
        // Frictionless settling steps (see `SolverSettings::frictionless_settle_steps`).
        if self.step == 0 && self.settle_steps > 0 {
            self.set_friction(0.0);
        } else if self.step == self.settle_steps as u64 && self.settle_steps > 0 {
            self.set_friction(self.mu);
            let centres = self.wheel_centres_deck();
            for (i, centre) in centres.iter().enumerate() {
                self.p_contact0_deck[i] = self.contact_point_deck(i, centre);
            }
        }
        // The external loads, from the world into rapier's frame.
        let iso_frame_world = self.iso_world_frame().inverse();
        if self.deck_frame {
            let field_next = DeckFrameField::new(deck_next, &self.g_world);
            let field = self.field_now.mean(&field_next);
            self.field_now = field_next;
            for rider in &self.riders {
                let b = &mut self.bodies[rider.handle];
                b.reset_forces(false);
                b.reset_torques(false);
                let r = rot_from_rapier(b.position().rotation).to_rotation_matrix();
                let inertia = r * rider.inertia_local * r.transpose();
                let f = field.force(
                    rider.mass,
                    &com_world(b, &rider.com_local),
                    &vec_from_rapier(b.linvel()),
                );
                let tau = field.torque(&inertia, &vec_from_rapier(b.angvel()));
                b.add_force(vec_to_rapier(&f), false);
                b.add_torque(vec_to_rapier(&tau), false);
            }
        } else {
            self.bodies[self.deck]
                .set_next_kinematic_position(iso_to_rapier(&deck_next.iso_world_deck));
            for rider in &self.riders {
                let b = &mut self.bodies[rider.handle];
                b.reset_forces(false);
                b.reset_torques(false);
            }
        }
        self.apply_tyre_forces();
        {
            let com = self.riders[0].com_local;
            let heli = &mut self.bodies[self.heli];
            for f in forces {
                add_force_at(
                    heli,
                    &com,
                    &(iso_frame_world.rotation * f.force_world),
                    &(iso_frame_world * Point3::from(f.p_world)).coords,
                );
            }
            heli.add_torque(
                vec_to_rapier(&(iso_frame_world.rotation * torque_world)),
                false,
            );
        }
        self.pipeline.step(
            self.gravity,
            &self.params,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibody_joints,
            &mut self.soft_bodies,
            &mut self.ccd_solver,
            &(),
            &(),
        );
        self.step += 1;
        self.deck_now = *deck_next;
        let t_start = self.t;
        self.t = t_start + self.params.dt;
        self.readout(t_start)
    }

    /// The pose of rapier's frame in the world: the identity, or the deck's pose (deck frame).
    fn iso_world_frame(&self) -> Isometry3<f64> {
        if self.deck_frame {
            self.deck_now.iso_world_deck
        } else {
            Isometry3::identity()
        }
    }

    /// The deck's pose in rapier's frame.
    fn iso_frame_deck(&self) -> Isometry3<f64> {
        iso_from_rapier(self.bodies[self.deck].position())
    }

    fn iso_world_deck(&self) -> Isometry3<f64> {
        self.iso_world_frame() * self.iso_frame_deck()
    }

    /// Centres of the wheels' spheres, deck frame.
    fn wheel_centres_deck(&self) -> [Vector3<f64>; 3] {
        let iso_deck_frame = self.iso_frame_deck().inverse();
        std::array::from_fn(|i| {
            let iso_frame_wheel = iso_from_rapier(self.bodies[self.wheel_bodies[i]].position());
            (iso_deck_frame * iso_frame_wheel * Point3::from(self.wheel_centres_local[i])).coords
        })
    }

    /// Lowest point of wheel `i`'s sphere towards the deck, deck frame, from its centre.
    fn contact_point_deck(&self, i: usize, centre_deck: &Vector3<f64>) -> Vector3<f64> {
        centre_deck - Vector3::new(0.0, 0.0, self.wheel_radii[i])
    }

    /// The tyres' forces over the coming step, from the state at its start, on the wheels' bodies.
    fn apply_tyre_forces(&mut self) {
        let Some(mut tyres) = self.tyres else {
            return;
        };
        let iso_frame_deck = self.iso_frame_deck();
        let centres = self.wheel_centres_deck();
        for (i, (tyre, &centre_deck)) in tyres.iter_mut().zip(&centres).enumerate() {
            let handle = self.wheel_bodies[i];
            let com_local = self.com_local_of(handle);
            let body = &self.bodies[handle];
            let p_frame = iso_frame_deck * Point3::from(centre_deck);
            let com = com_world(body, &com_local);
            let v_frame = vec_from_rapier(body.linvel())
                + vec_from_rapier(body.angvel()).cross(&(p_frame.coords - com));
            // The deck's own velocity at that point (none in the deck frame, where the deck is fixed).
            let v_deck_frame = if self.deck_frame {
                Vector3::zeros()
            } else {
                let d = &self.deck_now;
                d.v_o_world
                    + d.w_deck_world
                        .cross(&(p_frame.coords - d.iso_world_deck.translation.vector))
            };
            let v_deck = iso_frame_deck
                .rotation
                .inverse_transform_vector(&(v_frame - v_deck_frame));
            // Held over the whole step, the force is that of the step's middle: evaluated at the start, it would lag
            // the substeps' motion by half a step, a negative damping of ω·dt/4 (measured: the rocking decayed 17 %
            // too slowly over 3 s).
            let centre_mid = centre_deck + v_deck * (0.5 * self.params.dt);
            let supported = self.helideck.region(&centre_mid.xy()) != DeckRegion::Outside;
            let f = tyre.step(
                &centre_mid,
                &v_deck,
                self.wheel_radii[i],
                self.mu,
                supported,
            );
            self.tyre_forces[i] = f;
            let force_frame =
                iso_frame_deck.rotation * (f.friction_deck + Vector3::new(0.0, 0.0, f.normal));
            let point_frame = iso_frame_deck * Point3::from(f.p_contact_deck);
            add_force_at(
                &mut self.bodies[handle],
                &com_local,
                &force_frame,
                &point_frame.coords,
            );
        }
        self.tyres = Some(tyres);
    }

    /// Total contact force of the deck (its top and its net) on collider `c` over the last step, rapier's
    /// frame, N.
    fn deck_contact_force_frame(&self, c: ColliderHandle) -> Vector3<f64> {
        let mut impulse_on_c = Vector::ZERO;
        // The pairs of `c` itself (a few), not a look-up per piece of the deck (a net has a hundred).
        for pair in self.narrow_phase.contact_pairs_with(c) {
            let other = if pair.collider1 == c {
                pair.collider2
            } else {
                pair.collider1
            };
            if self.colliders.get(other).and_then(|o| o.parent()) != Some(self.deck) {
                continue;
            }
            // The impulse acts on body 2 along +normal and on body 1 along −normal (normal points from 1 to 2).
            let c_is_1 = pair.collider1 == c;
            for manifold in pair.solver_manifolds() {
                let normal = manifold.data.normal;
                let d1 = -normal;
                let t1 = d1.orthonormal_vector();
                let t2 = d1.cross(t1);
                for sc in &manifold.data.solver_contacts {
                    let pt = &manifold.points[sc.contact_indices()[0] as usize];
                    let on_body1 = -normal * pt.data.impulse
                        + t1 * pt.data.tangent_impulse.x
                        + t2 * pt.data.tangent_impulse.y;
                    impulse_on_c += if c_is_1 { on_body1 } else { -on_body1 };
                }
            }
        }
        vec_from_rapier(impulse_on_c) / self.params.dt
    }

    /// Total contact force of the deck on wheel `i` over the last step, rapier's frame, N.
    fn wheel_contact_force_frame(&self, i: usize) -> Vector3<f64> {
        self.deck_contact_force_frame(self.wheel_colliders[i])
    }

    fn readout(&self, t_start: f64) -> StepReadout {
        let iso_world_deck = self.iso_world_deck();
        let iso_frame_deck = self.iso_frame_deck();
        let mut wheels = [WheelReading::default(); 3];
        let centres = self.wheel_centres_deck();
        for (i, (w, centre)) in wheels.iter_mut().zip(&centres).enumerate() {
            // With a tyre: its force, and the net lip's contact if any.
            let f_deck = iso_frame_deck
                .rotation
                .inverse_transform_vector(&self.wheel_contact_force_frame(i))
                + self.tyre_forces[i].friction_deck
                + Vector3::new(0.0, 0.0, self.tyre_forces[i].normal);
            let p_contact_deck = self.contact_point_deck(i, centre);
            let (gap, tyre_deflection, slip) = match &self.tyres {
                Some(t) => {
                    let gap = t[i].gap(centre, self.wheel_radii[i]);
                    (gap, (-gap).max(0.0), t[i].slip_deck(centre))
                }
                None => {
                    let mut slip = p_contact_deck - self.p_contact0_deck[i];
                    slip.z = 0.0;
                    (p_contact_deck.z, 0.0, slip)
                }
            };
            *w = WheelReading {
                normal: f_deck.z,
                friction_deck: Vector3::new(f_deck.x, f_deck.y, 0.0),
                gap,
                tyre_deflection,
                p_contact_deck,
                slip_deck: slip,
            };
        }
        let (iso_world_body, v_cog_world, w_body_world) = self.heli_state_world();
        let body_contact_n = self
            .body_colliders
            .iter()
            .map(|&c| self.deck_contact_force_frame(c).norm())
            .sum();
        StepReadout {
            step: self.step,
            t: self.t,
            t_mid: 0.5 * (t_start + self.t),
            iso_world_body,
            iso_world_deck,
            v_cog_world,
            w_body_world,
            wheels,
            body_contact_n,
        }
    }

    /// The fuselage's body pose, CoG velocity and angular velocity, world frame (in the deck frame: the deck's
    /// motion composed with the motion relative to it).
    fn heli_state_world(&self) -> (Isometry3<f64>, Vector3<f64>, Vector3<f64>) {
        let heli = &self.bodies[self.heli];
        let (iso, v, w) = (
            iso_from_rapier(heli.position()),
            vec_from_rapier(heli.linvel()),
            vec_from_rapier(heli.angvel()),
        );
        if !self.deck_frame {
            return (iso, v, w);
        }
        let d = &self.deck_now;
        let q = d.iso_world_deck.rotation;
        let p_cog_world =
            d.iso_world_deck * Point3::from(com_world(heli, &self.riders[0].com_local));
        let r = p_cog_world.coords - d.iso_world_deck.translation.vector;
        (
            d.iso_world_deck * iso,
            d.v_o_world + d.w_deck_world.cross(&r) + q * v,
            d.w_deck_world + q * w,
        )
    }

    /// The helicopter's body pose (origin N) in the world frame and its CoG velocity (world, m/s), now.
    pub fn body_state(&self) -> (Isometry3<f64>, Vector3<f64>) {
        let (iso, v, _) = self.heli_state_world();
        (iso, v)
    }

    /// The helicopter's CoG in the world frame, m.
    pub fn p_cog_world(&self) -> Point3<f64> {
        let com = com_world(&self.bodies[self.heli], &self.riders[0].com_local);
        self.iso_world_frame() * Point3::from(com)
    }
}

/// A strut's joint: a multibody link (exact) or an impulse joint (with tyres), see [`SolverSettings::oleo_multibody`].
#[derive(Debug, Clone, Copy)]
enum StrutJoint {
    Impulse(ImpulseJointHandle),
    Multibody(MultibodyJointHandle),
}

/// A dynamic body of the scene: its mass, its inertia about its CoG in its own axes, and its CoG in its own frame,
/// kept here because rapier's `center_of_mass()` reads 0 until a body's first step (docs/rapier-findings.md).
struct Rider {
    handle: RigidBodyHandle,
    mass: f64,
    inertia_local: Matrix3<f64>,
    com_local: Vector3<f64>,
}

/// A body's CoG in rapier's frame, from its pose (valid before its first step, unlike `center_of_mass()`).
fn com_world(b: &RigidBody, com_local: &Vector3<f64>) -> Vector3<f64> {
    (iso_from_rapier(b.position()) * Point3::from(*com_local)).coords
}

/// Adds `force` (rapier's frame) at `point` to body `b`, its moment taken about the CoG `com_local`.
fn add_force_at(
    b: &mut RigidBody,
    com_local: &Vector3<f64>,
    force: &Vector3<f64>,
    point: &Vector3<f64>,
) {
    let arm = point - com_world(b, com_local);
    b.add_force(vec_to_rapier(force), false);
    b.add_torque(vec_to_rapier(&arm.cross(force)), false);
}

/// The rapier shape of an airframe collider, placed on the fuselage body (rapier's cylinders are along y, URDF's
/// along z).
fn airframe_shape(c: &BodyCollider) -> ColliderBuilder {
    let y_to_z = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2);
    let (builder, iso) = match &c.shape {
        ShapeDef::Box { half_extents: h } => {
            (ColliderBuilder::cuboid(h.x, h.y, h.z), c.iso_body_shape)
        }
        ShapeDef::Cylinder {
            radius,
            half_length,
        } => (
            ColliderBuilder::cylinder(*half_length, *radius),
            c.iso_body_shape * Isometry3::from_parts(Vector3::zeros().into(), y_to_z),
        ),
        ShapeDef::Sphere { radius } => (ColliderBuilder::ball(*radius), c.iso_body_shape),
        ShapeDef::Hull { points } => {
            let pts: Vec<Vector> = points.iter().map(|p| vec_to_rapier(&p.coords)).collect();
            // The loader checked that the points span a volume, so a hull exists.
            let hull =
                ColliderBuilder::convex_hull(&pts).unwrap_or_else(|| ColliderBuilder::ball(1e-3));
            (hull, c.iso_body_shape)
        }
    };
    builder.position(iso_to_rapier(&iso))
}

/// The deck's colliders, deck frame: its top (a prism of its shape whose top face is z = 0) and, with a net, the
/// net's ledge (flush with the deck, out to the net's width) and the lip at its outer edge, in segments that tile
/// the ring between mitred outlines.
fn deck_shapes(h: &Helideck) -> Vec<(ColliderBuilder, bool)> {
    let hz = DECK_HALF_THICKNESS_M;
    let (cx, cy) = (h.centre_deck.x, h.centre_deck.y);
    let prism = |inner: &[Vector2<f64>], outer: &[Vector2<f64>], z_lo: f64, z_hi: f64| {
        let mut pts = Vec::new();
        for p in inner.iter().chain(outer) {
            pts.push(Vector::new(p.x, p.y, z_lo));
            pts.push(Vector::new(p.x, p.y, z_hi));
        }
        ColliderBuilder::convex_hull(&pts)
    };
    let mut out = vec![(
        match h.shape {
            HelideckShape::Circle => ColliderBuilder::cylinder(hz, h.apothem()).position(
                iso_to_rapier(&Isometry3::from_parts(
                    Vector3::new(cx, cy, -hz).into(),
                    UnitQuaternion::from_axis_angle(
                        &Vector3::x_axis(),
                        std::f64::consts::FRAC_PI_2,
                    ),
                )),
            ),
            HelideckShape::Square => ColliderBuilder::cuboid(h.apothem(), h.apothem(), hz)
                .translation(Vector::new(cx, cy, -hz)),
            HelideckShape::Octagon => {
                prism(&h.outline(0.0), &[], -2.0 * hz, 0.0).expect("an octagon has a hull")
            }
        },
        false,
    )];
    if let Some(w) = h.net_width_m {
        let rings = [
            (h.outline(0.0), h.outline(w), -2.0 * hz, 0.0, false),
            (
                h.outline(w - NET_LIP_WIDTH_M),
                h.outline(w),
                -2.0 * hz,
                helistab_models::NET_LIP_HEIGHT_M,
                true,
            ),
        ];
        for (inner, outer, z_lo, z_hi, lip) in &rings {
            let n = inner.len();
            for k in 0..n {
                let j = (k + 1) % n;
                if let Some(piece) =
                    prism(&[inner[k], inner[j]], &[outer[k], outer[j]], *z_lo, *z_hi)
                {
                    out.push((piece, *lip));
                }
            }
        }
    }
    out
}
