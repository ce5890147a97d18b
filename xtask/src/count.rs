//! A count and its noun as a person writes them: "1 run", "2 runs", "0 runs".

/// `n` and `noun` (singular, made plural with an `s`), as in `count(1, "run")` = "1 run".
pub(crate) fn count(n: usize, noun: &str) -> String {
    if n == 1 { format!("1 {noun}") } else { format!("{n} {noun}s") }
}

#[cfg(test)]
mod tests {
    use super::count;

    #[test]
    fn one_is_singular_and_every_other_count_plural() {
        assert_eq!(count(1, "run"), "1 run");
        assert_eq!(count(0, "run"), "0 runs");
        assert_eq!(count(2, "shard"), "2 shards");
    }
}
