//! One way to declare an FMU's variables: [`variables!`](crate::variables) over a list of
//! typed entries. The list's order is the order of `ModelVariables`; each variable's value
//! reference is its position among the variables of its type ([`numbered`]), so nobody
//! numbers anything by hand, and each entry's name becomes a typed handle ([`Real`],
//! [`Integer`], [`Boolean`]) that the adaptor indexes its values with. The compiler checks
//! that an entry's handle type is the type its constructor declares, and that a block
//! ([`Reals`]) spans exactly the variables it says.
//!
//! Value references are positions, so a variable added to a released FMU goes at the end of
//! its type's entries: the references of the others stay what hosts already saved.

use crate::{VarType, Variable};

/// Gives each variable of `table` the next value reference of its type, in table order, so
/// that every type's references are dense (0..n), as the FMI layer indexes them.
pub const fn numbered<const N: usize>(mut table: [Variable; N]) -> [Variable; N] {
    let mut next = [0u32; 3];
    let mut i = 0;
    while i < N {
        let space = type_index(table[i].ty);
        table[i].vr = next[space];
        next[space] += 1;
        i += 1;
    }
    table
}

const fn type_index(ty: VarType) -> usize {
    match ty {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
    }
}

/// The value reference of entry `index`, refusing (at compile time, where handles are
/// built) an entry whose constructor declares another type than its handle.
const fn typed(table: &[Variable], index: usize, ty: VarType) -> u32 {
    let v = &table[index];
    if type_index(v.ty) != type_index(ty) {
        panic!("a variable's handle type differs from the type its constructor declares");
    }
    v.vr
}

const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// A Real variable of one FMU, by value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Real(pub u32);

/// An Integer variable of one FMU, by value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Integer(pub u32);

/// A Boolean variable of one FMU, by value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Boolean(pub u32);

impl Real {
    #[doc(hidden)]
    pub const fn entry(table: &[Variable], index: usize) -> Self {
        Real(typed(table, index, VarType::Real))
    }
}

impl Integer {
    #[doc(hidden)]
    pub const fn entry(table: &[Variable], index: usize) -> Self {
        Integer(typed(table, index, VarType::Integer))
    }
}

impl Boolean {
    #[doc(hidden)]
    pub const fn entry(table: &[Variable], index: usize) -> Self {
        Boolean(typed(table, index, VarType::Boolean))
    }
}

/// `N` Real variables with consecutive value references, which a model reads or writes as
/// one array (a state vector, a parameter group).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reals<const N: usize>(pub u32);

impl<const N: usize> Reals<N> {
    /// The block from `first` to `last`, both included; a span of another length than `N`
    /// fails to compile where the block is declared as a `const`.
    pub const fn span(first: Real, last: Real) -> Self {
        if last.0 < first.0 || (last.0 - first.0) as usize + 1 != N {
            panic!("a block's first and last variable do not span its length");
        }
        Reals(first.0)
    }

    /// The block, refusing at compile time a table whose Reals from the block's first
    /// reference are not named `names` in that order (the order a model's array expects).
    pub const fn named(self, table: &[Variable], names: [&str; N]) -> Self {
        let mut i = 0;
        while i < N {
            let vr = self.0 + i as u32;
            let mut j = 0;
            let mut found = false;
            while j < table.len() {
                let v = &table[j];
                if type_index(v.ty) == 0 && v.vr == vr {
                    if !str_eq(v.name, names[i]) {
                        panic!("a block's variables are not in the order its names give");
                    }
                    found = true;
                }
                j += 1;
            }
            if !found {
                panic!("a block runs past the table's Reals");
            }
            i += 1;
        }
        self
    }

    /// The `i`-th variable of the block.
    pub const fn at(self, i: usize) -> Real {
        if i >= N {
            panic!("index past the end of a block");
        }
        Real(self.0 + i as u32)
    }

    /// The value references of the block, in order.
    pub fn vrs(self) -> impl Iterator<Item = u32> {
        self.0..self.0 + N as u32
    }
}

/// Declares an FMU's variable table and a typed handle for each variable:
///
/// ```
/// use model_description::{variables, Variable};
/// variables! {
///     /// the table, in `ModelVariables` order
///     pub static VARIABLES;
///     /// thrust command
///     U_T: Real = Variable::real_input("u_t", 0.0).unit("N"),
///     X1: Real = Variable::real_output("x1").unit("m"),
///     ELASTIC: Boolean = Variable::boolean_parameter("elastic_joint", false),
/// }
/// assert_eq!((U_T.0, X1.0, ELASTIC.0), (0, 1, 0));
/// assert_eq!(VARIABLES[1].name, "x1");
/// ```
///
/// It expands to the `static` table, value references numbered by [`numbered`], and one
/// `pub const` handle per entry (`Real`, `Integer` or `Boolean`), checked at compile time
/// against the type the entry's constructor declares.
#[macro_export]
macro_rules! variables {
    (
        $(#[$table_meta:meta])*
        $table_vis:vis static $table:ident;
        $(
            $(#[$meta:meta])*
            $handle:ident : $ty:ident = $variable:expr
        ),+ $(,)?
    ) => {
        #[allow(non_camel_case_types, clippy::upper_case_acronyms)]
        enum __VariableIndex { $($handle,)+ __Count }

        $(#[$table_meta])*
        $table_vis static $table: [$crate::Variable; __VariableIndex::__Count as usize] =
            $crate::numbered([$($variable),+]);

        $(
            $(#[$meta])*
            pub const $handle: $crate::$ty =
                $crate::$ty::entry(&$table, __VariableIndex::$handle as usize);
        )+
    };
}
