// Keeping the user's work in the page: opens the IndexedDB store, claims this
// tab's session (tabs.ts), restores it after a reload, runs the Autosaver and
// guards the page: leaving it while the autosave is failing asks first.
// Invariants: without IndexedDB the studio still works and says that nothing
// is autosaved; a restore that fails leaves the store empty for the caller to
// fill (the stored records are not touched until the next successful load);
// an autosave from the localStorage era is taken over once, then removed.
// Cost: at start one read of this tab's records (the restore code loads only
// when there is something to restore); then the Autosaver's.
import { Autosaver, type AutosaveStatus, type AutosaveStore } from '../session/autosave';
import type { BaseParser, RestoredSession } from '../session/restore';
import type { SessionStore } from '../session/store';
import { IdbAutosaveStore } from './idb';
import { browserTabEnvironment, claimTab, type TabClaim } from './tabs';

/** What the start-up restore found. */
export type RestoreResult =
  | { readonly kind: 'restored'; readonly message: string; readonly warnings: readonly string[] }
  | { readonly kind: 'legacy'; readonly text: string; readonly source: string; readonly frame: number; readonly selection: string | null }
  | { readonly kind: 'none' }
  | { readonly kind: 'failed'; readonly message: string };

const LEGACY_SCENE = 'inbetween.autosave.v1';
const LEGACY_STATE = 'inbetween.autosave.v1.state';

/** The autosave of one tab. */
export class WorkKeeper {
  private constructor(
    private readonly store: SessionStore,
    private readonly records: AutosaveStore | null,
    private readonly claim: TabClaim | null,
    readonly saver: Autosaver | null,
    private readonly legacy: Storage | null,
  ) {
    window.addEventListener('pagehide', () => void saver?.flush());
    window.addEventListener('beforeunload', (e) => {
      if (saver?.status.state === 'failed') e.preventDefault();
    });
  }

  /** Opens storage and claims the tab's session; `onStatus` hears every autosave status. */
  static async open(store: SessionStore, onStatus: (status: AutosaveStatus | null) => void): Promise<WorkKeeper> {
    const legacy = localStorageOrNull();
    let records: AutosaveStore | null = null;
    let claim: TabClaim | null = null;
    try {
      records = new IdbAutosaveStore(indexedDB);
      claim = await claimTab(records, browserTabEnvironment());
    } catch {
      records = null;
    }
    const saver = records && claim ? new Autosaver(records, claim.id, store, { onStatus }) : null;
    if (!saver) onStatus(null);
    return new WorkKeeper(store, records, claim, saver, legacy);
  }

  /** This tab's session id (null without storage). */
  get sessionId(): string | null {
    return this.claim?.id ?? null;
  }

  /**
   * Restores this tab's session (or the one it continues) into the store;
   * `parse` parses a big base off the page (app.ts hands in the open's worker
   * parse: this layer may not import ui/files); without it every base is parsed here.
   */
  async restore(parse?: BaseParser): Promise<RestoreResult> {
    const from = this.claim?.restoreFrom;
    if (this.records && this.claim && from) {
      let records: Map<string, unknown> | null;
      try {
        records = await this.records.read(from);
      } catch (err) {
        return { kind: 'failed', message: `Could not read the autosave: ${err instanceof Error ? err.message : String(err)}` };
      }
      if (records) {
        const { restoreStored, serializeScene } = await import('../session/restore'); // only a reload needs it
        const base = records.get('base') as string | Blob;
        const r = await restoreStored(records, parse).catch((err: Error) => ({ ok: false as const, message: err.message }));
        if (!r.ok) return { kind: 'failed', message: `Could not restore the autosave: ${r.message}` };
        const same = from === this.claim.id;
        this.install(r.session, same ? base : serializeScene(r.session.scene), same);
        this.dropLegacy();
        const how = this.claim.reason === 'duplicate' ? 'a copy of the session of the tab this one was duplicated from'
          : this.claim.reason === 'reopen' ? 'the work of a closed tab' : 'your autosaved session';
        return { kind: 'restored', message: `Restored ${how} (${r.session.meta.name}); Examples… opens a fresh scene.`, warnings: r.session.warnings };
      }
    }
    return this.readLegacy();
  }

  /** Forgets the localStorage-era autosave (once the new one holds the work). */
  dropLegacy(): void {
    try {
      this.legacy?.removeItem(LEGACY_SCENE);
      this.legacy?.removeItem(LEGACY_STATE);
    } catch {
      /* nothing to drop */
    }
  }

  private install(r: RestoredSession, text: string | Blob, same: boolean): void {
    // The same session continues from its stored records (text: the base); a copy (a duplicated tab) writes itself out whole (text: its canonical text).
    const session = this.store.install(r.scene, r.meta.source, { frame: r.frame, selection: r.selection, text });
    this.store.history.restore(r.done, r.undone);
    if (same) this.saver?.resume(r.meta.revision, r.edits);
    session.engine.update();
    for (const p of r.poses) session.engine.setPose(p.object, p.matrix);
  }

  private readLegacy(): RestoreResult {
    try {
      const text = this.legacy?.getItem(LEGACY_SCENE);
      if (!text) return { kind: 'none' };
      const state = JSON.parse(this.legacy?.getItem(LEGACY_STATE) ?? '{}') as { source?: unknown; frame?: unknown; selection?: unknown };
      return {
        kind: 'legacy', text,
        source: typeof state.source === 'string' ? state.source : 'autosave',
        frame: typeof state.frame === 'number' ? state.frame : Number.NaN,
        selection: typeof state.selection === 'string' ? state.selection : null,
      };
    } catch {
      return { kind: 'none' };
    }
  }
}

function localStorageOrNull(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}
