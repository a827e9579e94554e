//! Work over many independent items on every core, in order.

/// Below this many items one thread does it all: starting threads costs more than they save.
const PARALLEL_FROM: usize = 1 << 15;

/// How many items each thread takes of `n`: all of them below [`PARALLEL_FROM`] or on one core.
pub fn chunk_len(n: usize) -> usize {
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    if n < PARALLEL_FROM || threads < 2 {
        n.max(1)
    } else {
        n.div_ceil(threads)
    }
}

/// `f` of every item, in order, over [`chunk_len`]'s threads.
pub fn map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let chunk = chunk_len(items.len());
    if chunk >= items.len() {
        return items.iter().map(f).collect();
    }
    std::thread::scope(|s| {
        let f = &f;
        let parts: Vec<_> = items
            .chunks(chunk)
            .map(|part| s.spawn(move || part.iter().map(f).collect::<Vec<R>>()))
            .collect();
        parts
            .into_iter()
            .flat_map(|p| p.join().expect("a worker of a pure map panicked"))
            .collect()
    })
}

/// `f` of each chunk of [`chunk_len`] items with its own `outputs` (the caller's slices of its
/// output arrays for the same items, one entry a chunk), each chunk on a thread of its own;
/// what each returned, in order.
pub fn fill<T: Sync, W: Send, R: Send>(
    items: &[T],
    outputs: Vec<W>,
    f: impl Fn(&[T], W) -> R + Sync,
) -> Vec<R> {
    let chunk = chunk_len(items.len());
    let pairs = items.chunks(chunk).zip(outputs);
    if chunk >= items.len() {
        return pairs.map(|(part, out)| f(part, out)).collect();
    }
    std::thread::scope(|s| {
        let f = &f;
        let handles: Vec<_> = pairs
            .map(|(part, out)| s.spawn(move || f(part, out)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a worker of a pure fill panicked"))
            .collect()
    })
}
