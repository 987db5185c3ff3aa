// Notices: one-line messages to the user, each under a key so that a newer message on the same
// matter replaces the older one. DOM only.
import { element } from './controls.ts';

export type NoticeKind = 'info' | 'warning' | 'error';

/** How long an info notice stays, ms (warnings and errors stay until dismissed or replaced). */
const INFO_MS = 8000;

export class Notices {
  constructor(private readonly area: HTMLElement) {}

  show(text: string, kind: NoticeKind = 'info', key?: string): void {
    if (key) this.clear(key);
    const notice = element('div', { class: `notice ${kind}`, role: kind === 'error' ? 'alert' : 'status' });
    if (key) notice.dataset.key = key;
    const close = element('button', { type: 'button', 'aria-label': 'Dismiss' }, '×');
    close.addEventListener('click', () => notice.remove());
    notice.append(element('p', {}, text), close);
    this.area.append(notice);
    if (kind === 'info') setTimeout(() => notice.remove(), INFO_MS);
  }

  clear(key: string): void {
    this.area.querySelector(`[data-key="${key}"]`)?.remove();
  }
}
