// The page's wiring: the parts (each in its own module, owning its state) and how they talk.
// Evolution runs in workers, one run per type, saved; the walker on screen has its own genome,
// evaluated again on every edit and simulated live on this thread; the walk chooser decides what is
// on screen.
import './page.css';
import { INDIVIDUAL_TYPES } from '../core/types.ts';
import { createBrowserPool, poolSizeFrom } from './browser-pool.ts';
import { GaitLabPanel } from './gait-lab-panel.ts';
import { replaySettings } from '../physics/replay.ts';
import { PageCharts } from './charts.ts';
import { byId, element } from './controls.ts';
import { EvolutionPanel } from './evolution-panel.ts';
import { FastForward } from './fast-forward.ts';
import { LivePanel } from './live-panel.ts';
import { Notices } from './notices.ts';
import { PopulationView } from './population-view.ts';
import { wireQuickBar } from './quick-bar.ts';
import { RaceView } from './race-view.ts';
import { VideoRecorder } from './recorder.ts';
import { ReplayControls } from './replay-controls.ts';
import { StatusLine } from './status-line.ts';
import { RunLocks } from './run-locks.ts';
import { browserStore, PageStorage, runKey } from './storage.ts';
import { WalkChooser } from './walk-chooser.ts';
import { sameWalk, WalkerPanel } from './walker-panel.ts';
import { WalkerView } from './view3d.ts';
import { previewBody } from './body-preview.ts';

function download(name: string, type: string, text: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const link = element('a', { href: url, download: name });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// An import's message shows under the import button, in the page's flow: it covers nothing.
const notices = new Notices(byId('notices'), { import: byId('import-notice') });
const storage = new PageStorage(browserStore());
const charts = new PageCharts({
  fitness: byId<HTMLCanvasElement>('chart-fitness'),
  modules: byId<HTMLCanvasElement>('chart-modules'),
  motion: byId<HTMLCanvasElement>('chart-motion'),
  torques: byId<HTMLCanvasElement>('chart-torques'),
  comparison: byId<HTMLCanvasElement>('chart-comparison'),
});
// ?full-resolution: no dynamic resolution (for screenshots on machines without a GPU).
const view = new WalkerView(byId('view'), { adaptiveResolution: !new URLSearchParams(location.search).has('full-resolution') });
// The population's walkers, drawn instead of the replay while the toggle is on (and a generation is in).
const population = new PopulationView(byId<HTMLInputElement>('population-toggle'), byId('population-status'), byId('view'));
view.addLayer(population);

const status = new StatusLine(byId('status'), {
  activeType: () => evolution.activeType,
  run: () => evolution.run,
  state: () => evolution.state,
  elsewhere: () => evolution.elsewhere,
  poolSize: () => pool.size,
  // Only once the walker on screen is the run's best itself (Start marks the view as following the
  // best before the first generation has one).
  bestGait: () => {
    const best = evolution.bestWalk();
    if (!best || !walker.hasWalker || walker.screen.source !== 'best' || !sameWalk(best, walker.screen.walk)) return null;
    return walker.shownGait();
  },
});
const search = new URLSearchParams(location.search);
// ?workers=N and ?wasm=per-worker are for measuring (npm run bench:page).
const pool = createBrowserPool(
  poolSizeFrom(search),
  (event) => {
    if (event.kind === 'busy') status.setBusy(event.busy);
    else {
      notices.show(
        `Worker ${event.worker + 1} stopped (${event.reason}); ${event.retrying ? 'a fresh one takes over its work' : 'its work failed'}.`,
        'warning',
        `worker-${event.worker}`,
      );
    }
  },
  { shareWasm: search.get('wasm') !== 'per-worker' },
);

const locks = new RunLocks({
  takeOverAsked: (type) => evolution.handOver(type),
  remoteChanged: (type) => evolution.remoteChanged(type),
});
const evolution: EvolutionPanel = new EvolutionPanel(
  {
    pool,
    storage,
    charts,
    notices,
    status,
    locks,
    download,
    population,
    generationTimed: (s) => fastForward.recordGeneration(s),
  },
  {
    bestChanged: () => {
      if (walker.screen.source === 'best') chooser.showBest();
    },
    started: () => chooser.followRun(),
    reset: (type, generations) => {
      if (walker.screen.source === 'best')
        walker.relabel('kept', `the best of the type-${type} run just reset (it had ${generations} generations)`);
      else walker.renderSource();
    },
  },
);
const replay = new ReplayControls(view, () => walker.refresh());
const live = new LivePanel({
  view,
  charts,
  notices,
  seconds: () => replay.seconds,
  slopeEdited: (degrees) => walker.editSlope(degrees),
  unavailable: () => {
    if (walker.hasShown) walker.refresh();
  },
});
// The gait lab measures the walker on screen in a worker, with its contacts recorded.
const gaitLabPanel = new GaitLabPanel({
  simulate: (walk) =>
    pool.simulate(walk.type, walk.genes, { ...replaySettings(walk.settings), contact: 'manifold' }, { trace: true }),
  onScreen: () => (walker.hasWalker ? walker.screen.walk : null),
});
const walker: WalkerPanel = new WalkerPanel({
  pool,
  view,
  charts,
  notices,
  live,
  replaySeconds: () => replay.seconds,
  bestAvailable: (walk) => evolution.bestWalk() !== null && walk.type === evolution.activeType,
  shown: (screen) =>
    storage.savePage({ activeType: evolution.activeType, onScreen: screen.source !== 'best' ? screen.walk : null }),
  gaitShown: () => {
    status.schedule();
    gaitLabPanel.walkerShown();
  },
});
const chooser = new WalkChooser({ walker, evolution, notices, download });
// The race (several walkers in one world) and the video recorder; a race and the population take turns.
const race = new RaceView({
  notices,
  host: byId('view'),
  onScreen: () => (walker.hasWalker ? walker.screen.walk : null),
  starting: () => population.setOn(false),
});
view.addLayer(race);
byId('population-toggle').addEventListener('change', () => {
  if (population.enabled) race.stop();
});
new VideoRecorder(view, notices);
const fastForward = new FastForward(view, () => evolution.state);
wireQuickBar();

evolution.form.type.addEventListener('change', () => {
  const type = evolution.form.selectedType;
  evolution.switchRun(type);
  if (walker.hasWalker)
    storage.savePage({ activeType: type, onScreen: walker.screen.source !== 'best' ? walker.screen.walk : null });
  chooser.typeSelected(type);
});
window.addEventListener('pagehide', () => evolution.flush());
// Another tab saved a run (this tab's copy follows it; only its writer saves it).
window.addEventListener('storage', (event) => {
  const type = INDIVIDUAL_TYPES.find((t) => event.key === runKey(t));
  if (type !== undefined) evolution.storedRunChanged(type);
});

/** One notice for every stored entry set aside while opening, with a way to keep them. */
function reportRejected(): void {
  const rejected = storage.rejected;
  if (rejected.length === 0) return;
  const list = rejected.map((entry) => `${entry.what}: ${entry.reason}`).join('; ');
  const count = rejected.length === 1 ? 'One saved entry' : `${rejected.length} saved entries`;
  const stuck = storage.stuck.length > 0 ? ' (the browser refused to move some; they stay where they were)' : '';
  notices.show(
    `${count} could not be read and ${rejected.length === 1 ? 'was' : 'were'} set aside, not deleted${stuck}: ${list}. The page opens without ${rejected.length === 1 ? 'it' : 'them'}.`,
    'warning',
    'rejected',
    [
      { label: 'Export them', run: () => download('walker-rejected-storage.json', 'application/json', storage.rejectedJson()) },
      {
        label: 'Discard',
        run: () => {
          if (!window.confirm('Delete the set-aside entries for good?')) return;
          storage.discardRejected();
          notices.clear('rejected');
        },
      },
    ],
  );
}

async function startUp(): Promise<void> {
  const memory = storage.loadPage();
  // A first visit (the page remembers nothing yet) opens the guide.
  if (memory === null) byId<HTMLDetailsElement>('guide').open = true;
  reportRejected();
  await locks.survey();
  evolution.switchRun(memory?.activeType ?? 3);
  await chooser.open(memory);
  status.schedule();
}

// ?body=NAME: a body of src/core/bodies.ts dropped and drawn from its description, instead of the walker (a test hook).
const previewed = search.get('body');
if (previewed !== null) void previewBody(previewed, view, notices);
else void startUp();
