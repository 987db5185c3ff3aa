// The gallery file as the tests read it: public/presets.json's entries (a walker each).
import { readFileSync } from 'node:fs';
import type { IndividualType } from '../src/core/types.ts';

export interface GalleryEntry {
  name: string;
  type: IndividualType;
  genes: number[];
  settings: Record<string, unknown>;
}

export const GALLERY = JSON.parse(readFileSync(new URL('../public/presets.json', import.meta.url), 'utf8')) as GalleryEntry[];

/** The gallery's first walker of a type; @throws when it has none. */
export function galleryWalker(type: IndividualType): GalleryEntry {
  const entry = GALLERY.find((p) => p.type === type);
  if (!entry) throw new Error(`the gallery has no type-${type} walker`);
  return entry;
}
