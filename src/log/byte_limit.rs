//! A reader that stops a stream at [`MAX_LOG_BYTES`](super::MAX_LOG_BYTES): a file's size is
//! checked before it is read, but a pipe, a FIFO or a device has no size, and a file can grow
//! while it is read. Whatever the source, no more than the limit is ever read.

use std::cell::Cell;
use std::io::Read;
use std::rc::Rc;

/// Reads at most `limit` bytes of `inner`; one more is an error, and [`ByteLimit::exceeded`]
/// (shared, so it can be asked after the reader was moved into a parser) says why.
pub struct ByteLimit<R> {
    inner: R,
    left: u64,
    exceeded: Rc<Cell<bool>>,
}

impl<R: Read> ByteLimit<R> {
    /// `inner`, limited to `limit` bytes.
    pub fn new(inner: R, limit: u64) -> Self {
        Self {
            inner,
            left: limit,
            exceeded: Rc::new(Cell::new(false)),
        }
    }

    /// A flag that turns true when the stream went on past the limit.
    pub fn exceeded(&self) -> Rc<Cell<bool>> {
        Rc::clone(&self.exceeded)
    }
}

impl<R: Read> Read for ByteLimit<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        if buf.is_empty() {
            return Ok(0);
        }
        if self.left == 0 {
            // Anything at all past the limit is too much.
            let mut probe = [0u8; 1];
            return match self.inner.read(&mut probe)? {
                0 => Ok(0),
                _ => {
                    self.exceeded.set(true);
                    Err(std::io::Error::other(
                        "the stream goes on past the log size limit",
                    ))
                }
            };
        }
        let room = buf
            .len()
            .min(usize::try_from(self.left).unwrap_or(usize::MAX));
        let n = self.inner.read(&mut buf[..room])?;
        self.left -= n as u64;
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_limit_is_read_and_one_byte_more_refused() {
        let data = vec![7u8; 100];
        let mut exact = ByteLimit::new(data.as_slice(), 100);
        let mut out = Vec::new();
        exact.read_to_end(&mut out).unwrap();
        assert_eq!(out.len(), 100);
        assert!(!exact.exceeded().get());

        let mut short = ByteLimit::new(data.as_slice(), 99);
        let flag = short.exceeded();
        assert!(short.read_to_end(&mut Vec::new()).is_err());
        assert!(flag.get());
    }
}
