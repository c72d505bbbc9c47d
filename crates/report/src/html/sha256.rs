//! The SHA-256 of a file's bytes as lowercase hexadecimal, to tell whether a mission file still is the
//! one a run recorded: the same digest, by the same crate (sha2), as the mission reader records.

use sha2::{Digest, Sha256};

/// SHA-256 of `bytes` as 64 lowercase hexadecimal digits.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::sha256_hex;

    /// FIPS 180-2 appendix B.1 and B.2 (one block, two blocks), and the well-known digest of the empty
    /// message (as `sha256sum` prints it).
    #[test]
    fn nist_examples() {
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        assert_eq!(
            sha256_hex(b"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"
        );
        assert_eq!(
            sha256_hex(b""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
    }

    /// A message of exactly 55, 56 and 64 bytes exercises every padding branch; digests as `sha256sum`
    /// prints them for those many `a`s.
    #[test]
    fn padding_lengths() {
        let digests: Vec<String> = [55usize, 56, 64]
            .iter()
            .map(|&n| sha256_hex(&vec![b'a'; n]))
            .collect();
        assert_eq!(
            digests[0],
            "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"
        );
        assert_eq!(
            digests[1],
            "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"
        );
        assert_eq!(
            digests[2],
            "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"
        );
    }
}
