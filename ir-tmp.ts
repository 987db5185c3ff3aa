import { randomGenes } from './src/core/genome.ts';
import { Random } from './src/core/random.ts';
import { settingsForType } from './src/core/settings.ts';
import { loadAmmoNode } from './src/physics/ammo-node.ts';
import { HumanoidWorld } from './src/physics/humanoid.ts';
import { simulate } from './src/physics/simulate.ts';
const ammo = await loadAmmoNode();
const type = Number(process.env.TYPE ?? 3) as 3;
const dt = Number(process.env.DT ?? 0.01);
const n = Number(process.env.N ?? 10);
const settings = settingsForType(type, { dt, ...(process.env.LIMITS ? { limits: process.env.LIMITS } : {}) });
const rng = new Random(1);
const genomes = Array.from({ length: n }, () => randomGenes(type, rng));
if (process.env.MODE === 'bare') { for (let i = 0; i < genomes.length; i++) { const w = new HumanoidWorld(ammo, settings); const tq = { leftThigh: 0, rightThigh: 0, leftShin: 0, rightShin: 0 }; for (let k = 0; k < 4 / dt; k++) { const p = 2 * Math.PI * k * dt; tq.leftThigh = 80 * Math.sin(p); tq.rightThigh = -tq.leftThigh; tq.leftShin = 80 * Math.cos(p); tq.rightShin = -tq.leftShin; w.applyTorques(tq); w.stepUnguarded(); } w.destroy(); } }
else for (const g of genomes) simulate(ammo, type, g, settings);
