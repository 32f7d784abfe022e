//! Run options taken from several sources: the command line over the experiment file
//! over the default.

use super::runner::DEFAULT_CHECKPOINT_EVERY;
use std::time::Duration;

/// The wall time between checkpoints of a running job (`None`: only when stopping): the
/// command line's `cli` (`0`: only when stopping), else the file's `checkpoint_every`
/// (`Some(None)` for its `0`), else [`DEFAULT_CHECKPOINT_EVERY`].
pub fn checkpoint_every(cli: Option<Duration>, file: Option<Option<Duration>>) -> Option<Duration> {
    match (cli, file) {
        (Some(d), _) => (!d.is_zero()).then_some(d),
        (None, Some(from_file)) => from_file,
        (None, None) => Some(DEFAULT_CHECKPOINT_EVERY),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_line_beats_the_file_which_beats_the_default() {
        let m = Duration::from_secs(60);
        let h = Duration::from_secs(3600);
        assert_eq!(checkpoint_every(Some(m), Some(Some(h))), Some(m));
        assert_eq!(checkpoint_every(Some(Duration::ZERO), Some(Some(h))), None);
        assert_eq!(checkpoint_every(None, Some(Some(h))), Some(h));
        assert_eq!(checkpoint_every(None, Some(None)), None);
        assert_eq!(checkpoint_every(None, None), Some(DEFAULT_CHECKPOINT_EVERY));
    }
}
