import { readFileSync } from 'node:fs';
import { loadAmmoNode } from './src/physics/ammo-node.ts';
import { simulate } from './src/physics/simulate.ts';
import { resolveSettings } from './src/core/settings.ts';
const ammo = await loadAmmoNode();
for (const f of ['0', '1', '2', 't7s3']) {
  const w = JSON.parse(readFileSync(`/tmp/contact-presets/${f}.json`, 'utf8'));
  const s = resolveSettings({ ...w.settings, contact: 'manifold' });
  const r = simulate(ammo, w.type, w.genes, s, { trace: true });
  const tr = r.trace!;
  const bins = { early: 0, late: 0, mid: 0, both: 0 };
  const W = Math.round(0.05 / s.dt);
  for (const side of ['leftContact', 'rightContact'] as const) {
    // contact runs
    let i = 0;
    while (i < tr.length) {
      if (!tr[i]![side]!.inContact) { i++; continue; }
      let j = i; while (j < tr.length && tr[j]![side]!.inContact) j++;
      for (let k = i; k < j; k++) {
        const slip = tr[k]![side]!.slipSpeed * s.dt;
        const other = side === 'leftContact' ? 'rightContact' : 'leftContact';
        if (k - i < W) bins.early += slip; else if (j - k <= W) bins.late += slip; else bins.mid += slip;
        if (tr[k]![other]!.inContact) bins.both += slip;
      }
      i = j;
    }
  }
  const total = bins.early + bins.late + bins.mid;
  console.log(f, 'total', total.toFixed(2), 'first 0.05 s of contact', (100 * bins.early / total).toFixed(0) + '%', 'last 0.05 s', (100 * bins.late / total).toFixed(0) + '%', 'mid', (100 * bins.mid / total).toFixed(0) + '%', 'while both feet down', (100 * bins.both / total).toFixed(0) + '%');
}
