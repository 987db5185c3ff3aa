// Every physical constant and gene range of the model, each with its source: a thesis table or
// equation, or "chosen" where the thesis gives none (docs/MODEL.md §2–6). Nothing else defines these.

/** Gravity, m/s² (thesis uses g = 10; docs/MODEL.md §1). */
export const GRAVITY = 10;

/** Body segments (thesis Table 2 for lengths and masses; radii chosen, docs/MODEL.md §2). */
export const BODY = {
  pelvis: {
    /** Sphere radius, m (Table 2 length 0.08655 taken as radius). */
    radius: 0.08655,
    /** kg, Table 2. */
    mass: 9.9718,
    /** Hip joints at pelvis centre ± this in X, m (chosen). */
    hipHalfWidth: 0.1,
  },
  thigh: {
    /** Joint to joint, m (Table 2). */
    length: 0.4015,
    /** kg, Table 2. */
    mass: 10.3368,
    /** Capsule radius, m (chosen). */
    radius: 0.06,
  },
  shin: {
    /** Joint to joint, m (Table 2, "pierna"). */
    length: 0.4015,
    /** kg, Table 2. */
    mass: 3.1609,
    /** Capsule radius, m (chosen). */
    radius: 0.045,
  },
  foot: {
    /** Capsule length along Z, end to end, m (chosen: the thesis gives none). */
    length: 0.2,
    /** kg, Table 2. */
    mass: 1.0001,
    /** Capsule radius, m (chosen). */
    radius: 0.04,
    /** Foot centre ahead (+Z) of the ankle, m (chosen). */
    forwardOffset: 0.05,
  },
} as const;

/** The pelvis's moment of inertia, kg·m²: a solid sphere's. The hip axis runs through its centre, so
 *  with a free pelvis only the hips' torques turn it (not gravity, not the joints' forces). */
export const PELVIS_INERTIA = (2 / 5) * BODY.pelvis.mass * BODY.pelvis.radius ** 2;

/** Joint limits of the relative angle, rad (thesis Fig. 7 / §3; docs/MODEL.md §2). */
export const JOINT_LIMITS = {
  hip: { low: -Math.PI / 4, high: Math.PI / 4 },
  knee: { low: -Math.PI, high: Math.PI },
  /** Anatomical knee option (beyond the thesis, docs/MODEL.md §2.3): flexion only, 0 = straight. */
  anatomicalKnee: { low: 0, high: 2.6 },
  ankle: { low: 0, high: 0 },
} as const;

/** Contact properties (docs/MODEL.md §2: effective foot–ground friction 0.75, restitution 0; chosen). */
export const CONTACT = {
  /** Bullet multiplies the two bodies' coefficients: the ground is 1, so bodies carry the effective value. */
  groundFriction: 1,
  bodyFriction: 0.75,
  restitution: 0,
} as const;

/** Fitness (thesis §6.2, eqs. 15–20). */
export const FITNESS = {
  /** Sharpness C of every module. */
  sharpness: 5,
  /** Target forward speed, m/s (eq. 17). */
  targetSpeed: 0.7,
  /** Below this horizontal speed, m/s, the direction d·ẑ counts as 0 (chosen). */
  minDirectionSpeed: 1e-6,
  /** Gait term's target cadence, alternating touch-downs per second (chosen: 0.7 m/s in 0.45 m steps). */
  targetCadence: 1.5,
  /** Gait term's weight w on the feet's slip, exp(−w · slip / distance) (chosen; the setting slipWeight). */
  slipWeight: 1,
  /** Gait term's weight a on alternation, (share of alternating touch-downs)^a (the setting
   *  alternationWeight; 0, as before it existed, so that old walks replay). */
  alternationWeight: 0,
} as const;

/** Start function lasts this long, s (thesis §5). */
export const START_FUNCTION_DURATION = 0.7;

/** Seed phase offset Δ of the right leg, s (thesis eq. 14 writes π/2). */
export const SEED_PHASE_OFFSET = Math.PI / 2;

/** A fall: pelvis below this fraction of its start height (docs/MODEL.md §6, chosen). */
export const FALL_HEIGHT_FRACTION = 0.5;

/**
 * Foot contact for the gait diagnostics, from the foot's clearance above the ground, m (chosen).
 * Hysteresis so that a foot skimming the ground does not count as many touch-downs.
 */
export const FOOT_CONTACT = {
  /** A foot in the air touches down when its clearance falls below this, m. */
  touchDownClearance: 0.005,
  /** A foot on the ground lifts off when its clearance rises above this, m. */
  liftOffClearance: 0.015,
} as const;

/**
 * Foot contact from Bullet's contact manifolds (docs/MODEL.md §6.1; chosen). Bullet keeps a
 * manifold point while the shapes are within its breaking threshold (2 cm); a point counts as
 * contact only within `distance` of touching (negative: penetrating).
 */
export const CONTACT_POINTS = {
  /** Largest signed distance (m) of a manifold point that counts as contact. */
  distance: 0.001,
  /** A point on the foot body counts as the foot's (not the shin capsule's, when kneeling) within
   *  this distance (m) of the foot capsule's surface. */
  footSurface: 0.005,
  /** A return to contact counts as a touch-down only after this long out of contact, s: shorter
   *  gaps are bounces and skims within one stance (chosen, measured on the gallery's walkers and
   *  type 7: gaps are under 0.045 s or from 0.05 s up, swings from about 0.2 s; docs/MODEL.md §6.1). */
  minAirTime: 0.05,
} as const;

/** Both feet off the ground for longer than this, s, is a flight, a phase of the gait; shorter, a
 *  contact's flicker (chosen: more than one physics step at 1/120 s, so one sample off is not a
 *  flight and two are; docs/MODEL.md §6). The gait diagnostics and the gait lab read it. */
export const FLIGHT_TOLERANCE = 0.01;

/** Genes may exceed their range by this fraction of the range's largest bound (rounding in text round trips). */
export const GENE_RANGE_TOLERANCE = 1e-12;

export interface GeneRange {
  min: number;
  max: number;
}

export interface ActuatorRanges {
  amplitude: GeneRange;
  frequency: GeneRange;
  phase: GeneRange;
  constant: GeneRange;
}

const PHASE: GeneRange = { min: -Math.PI, max: Math.PI };
const sym = (a: number): GeneRange => ({ min: -a, max: a });

/** Gene ranges: thesis Table 4 (start function) and Table 5 (actuators); frequencies in 1/s. */
export const GENE_RANGES = {
  startFunction: {
    thigh: { amplitude: sym(30), frequency: { min: 0.01, max: 10 }, phase: PHASE, constant: sym(10) },
    shin: { amplitude: sym(60), frequency: { min: 0.01, max: 10 }, phase: PHASE, constant: sym(10) },
  },
  generic: {
    thigh: { amplitude: sym(30), frequency: { min: 0.01, max: 10 }, phase: PHASE, constant: sym(10) },
    shin: { amplitude: sym(60), frequency: { min: 0.01, max: 10 }, phase: PHASE, constant: sym(10) },
  },
  doubleCosine: {
    thigh: { amplitude: sym(50), frequency: { min: 0.01, max: 5 }, phase: PHASE, constant: sym(30) },
    shin: { amplitude: sym(30), frequency: { min: 0.01, max: 5 }, phase: PHASE, constant: sym(30) },
  },
  fourier2: {
    thigh: { amplitude: sym(60), frequency: { min: 0.01, max: 10 }, phase: PHASE, constant: sym(10) },
    shin: { amplitude: sym(30), frequency: { min: 0.01, max: 10 }, phase: PHASE, constant: sym(10) },
  },
  fourier9: {
    thigh: { amplitude: sym(60), frequency: { min: 0.1, max: 2 }, phase: PHASE, constant: sym(10) },
    shin: { amplitude: sym(60), frequency: { min: 0.1, max: 2 }, phase: PHASE, constant: sym(10) },
  },
} as const satisfies Record<string, { thigh: ActuatorRanges; shin: ActuatorRanges }>;

/** Segment mass fractions of the whole body, centre of mass from the proximal end as a fraction of
 *  the segment's length, and radius of gyration about the centre of mass as a fraction of it:
 *  Dempster's (1955) data as Winter (2009, Biomechanics and Motor Control of Human Movement,
 *  Table 4.1) gives them. HAT: head, arms and trunk, from the greater trochanter to the shoulder. */
export const ANTHROPOMETRY = {
  hat: { mass: 0.678, centre: 0.626, gyration: 0.496 },
  /** Thigh, leg and foot together (the thesis's own segments are kept as they are). */
  totalLeg: { mass: 0.161 },
} as const;

/** The body that walks like a person (docs/MODEL.md §2.5): the thesis's legs, a trunk and feet on
 *  ankles. The whole body's mass is the one whose leg (Winter's 0.161 of it) the thesis's thigh,
 *  shin and foot make; the head, arms and trunk take Winter's share of it. */
/** The HAT's length, greater trochanter to shoulder, m (chosen: 0.288 of a 1.68 m person, whose
 *  hip is as high as the thesis's). */
const HAT_LENGTH = 0.48;

export const PERSON = (() => {
  const leg = BODY.thigh.mass + BODY.shin.mass + BODY.foot.mass;
  const mass = leg / ANTHROPOMETRY.totalLeg.mass;
  const hat = ANTHROPOMETRY.hat.mass * mass;
  return {
    /** The whole body, kg (about 90). */
    mass,
    /** Head, arms, trunk and pelvis as one rigid body, kg (about 61; the thesis's pelvis part of it). */
    hatMass: hat,
    /** The HAT's centre of mass above the hip axis, m: Winter's 0.626 of its length. */
    hatCentreHeight: ANTHROPOMETRY.hat.centre * HAT_LENGTH,
    /** The HAT's moment of inertia in pitch about its centre of mass, kg·m²: Winter's radius of
     *  gyration, 0.496 of its length. */
    hatInertia: hat * (ANTHROPOMETRY.hat.gyration * HAT_LENGTH) ** 2,
    /** The trunk's capsule (drawing and collisions), m (chosen). */
    trunkRadius: 0.12,
    trunkLength: 0.36,
    foot: {
      /** Capsule radius, m, and its length heel to toe, m (chosen: 0.152 of a 1.68 m person, Winter). */
      radius: 0.03,
      length: 0.25,
      /** The heel's end behind the ankle, m (chosen). */
      heel: 0.06,
      /** The ankle's height above the sole, m (chosen). */
      ankleHeight: 0.07,
    },
    /** The ankle's range, rad: dorsiflexion + (toe up), plantarflexion − (chosen: within adults'
     *  20° and 50°). */
    ankleLimits: { low: -0.6, high: 0.35 },
    /** The hip's range, rad: flexion + (thigh forward), extension − (chosen: within adults' 120° and 20°). */
    hipLimits: { low: -0.5, high: 1.6 },
    /** The knee's range, rad: flexion only, as the anatomical knee's (0..2.6). */
    kneeLimits: { low: 0, high: 2.6 },
    /** Each joint's strongest torque, N·m (chosen: strong enough to hold the 61 kg trunk 0.3 m off
     *  the hip at 45°, 130 N·m, with room to balance). */
    torqueLimits: { hip: 250, knee: 200, ankle: 150 },
  } as const;
})();

/** The person body in 3D (docs/MODEL.md §2.6): where its hips sit and the ranges of the axes the
 *  planar body does not have, rad. Ranges: the American Academy of Orthopaedic Surgeons' averages
 *  (Joint Motion: Method of Measuring and Recording, 1965) — hip abduction 45°, adduction 30°,
 *  internal and external rotation 45° each; ankle (subtalar) inversion 35°, eversion 15°. */
export const PERSON_3D = {
  /** Each hip joint's centre from the midline, m: 0.36 of an inter-ASIS width of 0.25 m (Bell,
   *  Pedersen & Brand 1990, J. Biomech. 23:617: the centre 14 % of that width medial to the ASIS). */
  hipHalfWidth: 0.09,
  /** Abduction + (the thigh out to its own side), adduction −. */
  hipAbduction: { low: -0.52, high: 0.79 },
  /** Internal rotation + (toe in), external −. */
  hipRotation: { low: -0.79, high: 0.79 },
  /** Inversion + (the sole turned in), eversion −. */
  ankleInversion: { low: -0.26, high: 0.61 },
  /** Each foot: two capsules side by side, each of this radius, m, their axes this far either side
   *  of the foot's midline, m: a sole 0.10 m wide (chosen: an adult's forefoot is 0.09–0.10), the
   *  type 8 foot's length, heel and ankle height, half its mass each. */
  foot: { radius: 0.025, halfSpacing: 0.025 },
} as const;
