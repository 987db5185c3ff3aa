// The words a setting may take, each list with the union it makes. A leaf module: the settings, the
// controllers and the physics read these without importing one another. What each word means is
// said once, in the setting's declaration (src/core/settings.ts).

/** "segment": torque on the segment alone (the thesis's); "joint": and its opposite on the parent body. */
export const TORQUE_MODES = ['segment', 'joint'] as const;
export type TorqueMode = (typeof TORQUE_MODES)[number];

/** "seed": Δ = π/2 s as eq. 14 writes; "half-period": half the actuator's fundamental period. */
export const PHASE_MODES = ['seed', 'half-period'] as const;
export type PhaseMode = (typeof PHASE_MODES)[number];

export const KNEE_MODES = ['thesis', 'anatomical'] as const;
export type KneeMode = (typeof KNEE_MODES)[number];

export const LIMIT_MODES = ['motor', 'speculative', 'near'] as const;
export type LimitMode = (typeof LIMIT_MODES)[number];

export const PELVIS_MODES = ['locked', 'free'] as const;
export type PelvisMode = (typeof PELVIS_MODES)[number];

export const CONTACT_MODES = ['height', 'manifold'] as const;
export type ContactMode = (typeof CONTACT_MODES)[number];

export const ACTUATION_MODES = ['force', 'impulse'] as const;
export type ActuationMode = (typeof ACTUATION_MODES)[number];

export const PELVIS_PD_MODES = ['explicit', 'stable'] as const;
export type PelvisPdMode = (typeof PELVIS_PD_MODES)[number];

export const JOINT_PD_MODES = ['activated', 'stable'] as const;
export type JointPdMode = (typeof JOINT_PD_MODES)[number];

export const TRIAL_SCORE_MODES = ['mean', 'worst', 'mean-worst'] as const;
export type TrialScoreMode = (typeof TRIAL_SCORE_MODES)[number];

export const CONTACT_FORCE_MODES = ['bullet', 'touching'] as const;
export type ContactForceMode = (typeof CONTACT_FORCE_MODES)[number];
