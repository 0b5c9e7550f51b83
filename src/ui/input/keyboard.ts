// The page's keyboard dispatcher: window key events -> the binding table's
// actions and the held fly keys.
// Invariants: no binding fires while the focus is in a text field, select or
// textarea (Escape there hands the focus back to the page); every handled
// key has its default prevented (F3, F4, Ctrl+S and Ctrl+O never reach the
// browser; Space never scrolls the page, though it still presses a button or
// link that the keyboard focused); a window blur releases the fly keys so
// none stick.
// Cost: one table scan per key event.
import { isTypingTarget } from '../widgets/dom';
import { FlyKeys } from './fly';
import { type Action, type BindingContext, BINDINGS, matchBinding } from './keys';

/** Attaches the dispatcher; actions go to `onAction`, fly keys into `fly`; `contexts` says which panels' bindings act. */
export function attachKeyboard(fly: FlyKeys, onAction: (action: Action) => void, contexts: () => ReadonlySet<BindingContext> = () => new Set()): void {
  window.addEventListener('keydown', (e) => {
    if (isTypingTarget(e.target)) {
      fly.clear();
      if (e.key === 'Escape') (e.target as HTMLElement).blur();
      return;
    }
    const binding = matchBinding(e, BINDINGS, contexts());
    if (binding) {
      e.preventDefault();
      fly.chord();
      onAction(binding.action);
      return;
    }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.code === 'Space' && isPressable(e.target)) return; // Space presses a focused button
    if (fly.down(e.code, performance.now())) e.preventDefault();
  });
  window.addEventListener('keyup', (e) => {
    fly.up(e.code);
  });
  window.addEventListener('blur', () => fly.clear());
}

function isPressable(target: EventTarget | null): boolean {
  return target instanceof HTMLElement && (target.tagName === 'BUTTON' || target.tagName === 'A' || target.getAttribute('role') === 'treeitem');
}
