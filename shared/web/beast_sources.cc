// Boost.Asio's and Boost.Beast's own non-template code, compiled once here instead of in every
// file that uses them (BOOST_*_SEPARATE_COMPILATION, set on handpick_web for all its users):
// a quarter less compile time per Beast file.
#include <boost/asio/impl/src.hpp>
#include <boost/asio/ssl/impl/src.hpp>
#include <boost/beast/src.hpp>
